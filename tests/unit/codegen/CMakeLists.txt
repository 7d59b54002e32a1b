naut_gtest(test_codegen unit SOURCES codegen_test.cpp DEPS naut_codegen naut_lower)
