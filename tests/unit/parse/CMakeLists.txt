naut_gtest(test_parse unit
  SOURCES parse_test.cpp errors_test.cpp robust_test.cpp lexer_test.cpp
  DEPS naut_parse naut_ast naut_diag)
