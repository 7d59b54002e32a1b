# Test suites, each with a CTest label: unit, golden, e2e, slow (see README "Tests").

# GCC: one precompiled gtest + gmock header for every naut_gtest target (~1.3 s of each of ~80
# test files' compile otherwise). All of them compile with OpenMP, as the header's own target
# does, because GCC refuses the header when _OPENMP differs (CMake passes -Winvalid-pch, so any
# mismatch is a warning: an error in the -Werror ci tree). clang, stricter about flags, does
# without (the ASan tree).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # An executable, so that its flags (-fPIE) are the tests' own.
  add_executable(naut_gtest_pch gtest_pch.cpp)
  target_link_libraries(naut_gtest_pch PRIVATE GTest::gtest_main GTest::gmock OpenMP::OpenMP_CXX)
  target_compile_definitions(naut_gtest_pch PRIVATE
    NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NAUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    NAUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  target_precompile_headers(naut_gtest_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
  naut_warnings(naut_gtest_pch)
endif()

# naut_gtest(NAME LABEL SOURCES... DEPS ... [PREFIX P]): PREFIX names the tests P<Suite>.<Test>
# (for a second build of the same test files).
function(naut_gtest name label)
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;DEPS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NAUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    NAUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  naut_warnings(${name})
  if(TARGET naut_gtest_pch)  # -fopenmp for all: the header checks _OPENMP
    target_link_libraries(${name} PRIVATE OpenMP::OpenMP_CXX)
    target_precompile_headers(${name} REUSE_FROM naut_gtest_pch)
    # Through the precompiled header GCC 12 reports libstdc++'s std::string internals inlined
    # into a test as -Warray-bounds (the false positives of cmake/NautWarnings.cmake).
    if(CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${name} PRIVATE -Wno-array-bounds)
    endif()
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${ARG_PROPERTIES}
                       TEST_PREFIX "${ARG_PREFIX}" DISCOVERY_TIMEOUT 60)
  if(label STREQUAL "unit" OR label STREQUAL "golden")
    add_dependencies(naut_sanitized ${name})
  endif()
endfunction()

# naut_sanitized: what the sanitizer pass of scripts/test.sh runs (the unit and golden suites and,
# with NAUT_FUZZ, the fuzz targets), so that tree builds nothing it does not run.
add_custom_target(naut_sanitized)

# fuzz/ builds only with NAUT_FUZZ (clang), mpi/ only with NAUT_WITH_MPI; each folder decides.
# NAUT_E2E_TESTS=OFF leaves out the folders that only hold cases compiled by nautc (the
# sanitizer pass runs the unit and golden tests only, so it need not build them).
option(NAUT_E2E_TESTS "Build the end-to-end test folders (e2e, schemes, examples, reliability)" ON)
set(naut_e2e_only e2e schemes examples reliability)
foreach(dir unit golden runtime e2e import schemes examples reliability fuzz)
  if(NOT NAUT_E2E_TESTS AND dir IN_LIST naut_e2e_only)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(NAUT_WITH_MPI)
  add_subdirectory(mpi)
endif()

# Most end-to-end tests build their cases with `--no-native --opt 1`: a precompiled runtime header
# for that flag set too (nautc/driver/CMakeLists.txt prepares the default one).
if(NAUT_E2E_TESTS)
  file(GLOB_RECURSE naut_test_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/nrt/*.hpp)
  set(naut_test_pch_stamp ${CMAKE_BINARY_DIR}/lib/pch-tests.stamp)
  add_custom_command(OUTPUT ${naut_test_pch_stamp}
    COMMAND nautc prepare --no-native --opt 1
    COMMAND ${CMAKE_COMMAND} -E touch ${naut_test_pch_stamp}
    DEPENDS nautc ${naut_test_headers}
    COMMENT "Precompiling the runtime header for the tests' builds (--no-native --opt 1)"
    VERBATIM)
  add_custom_target(naut_tests_pch ALL DEPENDS ${naut_test_pch_stamp})
endif()
