# The XML importer (nautc/import): constructs, the paper's three forms, bad input, hostile names.
naut_gtest(test_import unit
  SOURCES expr_test.cpp case_test.cpp errors_test.cpp paper_test.cpp rebase_test.cpp
  DEPS naut_import naut_ast)
# The paper forms' printed .ntl through the parser and sema (skips while lib/ lacks a module).
naut_gtest(test_import_analyze unit
  SOURCES analyze_test.cpp
  DEPS naut_import naut_ast naut_parse naut_sema)
# An imported form and its hand-written twin give identical output (builds with the real nautc).
naut_gtest(test_import_equivalence e2e SOURCES equivalence_test.cpp)
target_compile_definitions(test_import_equivalence PRIVATE
  NAUTC="${CMAKE_BINARY_DIR}/bin/nautc" EQUIV_DIR="${CMAKE_CURRENT_SOURCE_DIR}/equiv")
if(TARGET nautc)
  add_dependencies(test_import_equivalence nautc)
endif()
