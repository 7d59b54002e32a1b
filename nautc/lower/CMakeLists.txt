naut_stage(lower SOURCES lower.cpp transient.cpp symmetry.cpp DEPS naut_ast naut_diag)
