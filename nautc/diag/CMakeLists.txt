naut_stage(diag SOURCES source.cpp diagnostics.cpp)
