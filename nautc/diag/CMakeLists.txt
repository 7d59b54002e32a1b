naut_stage(diag SOURCES source.cpp diagnostics.cpp big_stack.cpp DEPS Threads::Threads)
