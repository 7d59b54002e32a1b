naut_stage(lower SOURCES lower.cpp transient.cpp DEPS naut_ast naut_diag)
