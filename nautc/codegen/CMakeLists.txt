naut_stage(codegen SOURCES codegen.cpp setup.cpp step.cpp half.cpp expr.cpp strings.cpp mpi.cpp verlet.cpp
  invariants.cpp globals.cpp scratch.cpp
  DEPS naut_lower naut_ast naut_diag fmt::fmt)
