# Validation of the scheme library (lib/*.ntl) through the real compiler: each test compiles a
# small case under cases/ with bin/nautc, runs it with `--format vtk` into a temporary
# directory and checks its output against analytic or independently computed answers.
naut_gtest(test_schemes e2e
  SOURCES case_runner.cpp sph_test.cpp dem_test.cpp physics_test.cpp)
target_compile_definitions(test_schemes PRIVATE
  NAUTC="${CMAKE_BINARY_DIR}/bin/nautc" SCHEME_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases")
if(TARGET nautc)
  add_dependencies(test_schemes nautc)
endif()
