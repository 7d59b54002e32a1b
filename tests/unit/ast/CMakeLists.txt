naut_gtest(test_ast_printer unit
  SOURCES printer_test.cpp roundtrip_test.cpp
  DEPS naut_parse naut_ast naut_diag)
