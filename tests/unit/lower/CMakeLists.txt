naut_gtest(test_lower unit SOURCES lower_test.cpp DEPS naut_lower)

# The parity proof (lower/symmetry.hpp) on inline cases, parsed and checked like the sema tests.
naut_gtest(test_symmetry unit
  SOURCES symmetry_test.cpp ${PROJECT_SOURCE_DIR}/tests/unit/sema/sema_test_util.cpp
  DEPS naut_lower naut_sema naut_parse naut_ast naut_diag)
target_include_directories(test_symmetry PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/sema
                           ${PROJECT_SOURCE_DIR}/nautc)
target_compile_definitions(test_symmetry PRIVATE GRAVITY_NTL="${PROJECT_SOURCE_DIR}/lib/gravity.ntl"
                           DEM_NTL="${PROJECT_SOURCE_DIR}/lib/dem.ntl")
