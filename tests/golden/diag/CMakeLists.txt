# Diagnostic goldens: every *.ntl here is parsed and analysed; the rendered diagnostics must
# equal the *.expected beside it (empty for a clean case). One gtest per file, found when the
# tests run (DISCOVERY_MODE PRE_TEST), so a new file needs no CMake change.
# NAUT_UPDATE_GOLDEN=1 rewrites the .expected files instead of comparing.
add_executable(test_golden_diag golden_diag_test.cpp)
target_link_libraries(test_golden_diag PRIVATE naut_sema naut_parse naut_ast naut_diag
                      GTest::gtest_main)
target_compile_definitions(test_golden_diag PRIVATE NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
naut_warnings(test_golden_diag)
gtest_discover_tests(test_golden_diag DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS golden)
add_dependencies(naut_sanitized test_golden_diag)  # the sanitizer pass runs it (tests/CMakeLists.txt)
