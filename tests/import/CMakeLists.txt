# The XML importer (nautc/import): constructs, the paper's three forms, bad input, hostile names.
naut_gtest(test_import unit
  SOURCES expr_test.cpp case_test.cpp errors_test.cpp paper_test.cpp
  DEPS naut_import naut_ast)
# The paper forms' printed .ntl through the parser and sema (skips while lib/ lacks a module).
naut_gtest(test_import_analyze unit
  SOURCES analyze_test.cpp
  DEPS naut_import naut_ast naut_parse naut_sema)
