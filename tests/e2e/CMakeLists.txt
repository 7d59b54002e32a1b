# End-to-end tests: the real nautc compiles tests/e2e/cases/*.ntl and the executables run.
# They share one build cache (build/tests/e2e/work/cache), so repeated runs are cache hits.
naut_gtest(test_e2e e2e SOURCES e2e_test.cpp DEPS nrt PROPERTIES TIMEOUT 600)
target_compile_definitions(test_e2e PRIVATE
  NAUTC_PATH="$<TARGET_FILE:nautc>"
  E2E_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases"
  E2E_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(test_e2e nautc nrt)
