# Test suites, each with a CTest label: unit, golden, e2e, slow (see README "Tests").
# naut_gtest(NAME LABEL SOURCES... DEPS ...)
function(naut_gtest name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NAUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    NAUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  naut_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${ARG_PROPERTIES}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# fuzz/ builds only with NAUT_FUZZ (clang), mpi/ only with NAUT_WITH_MPI; each folder decides.
foreach(dir unit golden runtime e2e import schemes examples reliability fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(NAUT_WITH_MPI)
  add_subdirectory(mpi)
endif()
