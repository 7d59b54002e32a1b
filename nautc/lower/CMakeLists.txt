naut_stage(lower SOURCES lower.cpp DEPS naut_ast naut_diag)
