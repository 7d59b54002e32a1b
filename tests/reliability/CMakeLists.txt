# Reliability tests (docs/reliability.md): the bad-input catalogue, faults while running, restart
# and thread determinism, injection, and the `slow` soak. They drive the build tree's nautc and the
# case executables it builds (one shared compile cache under work/cache).
set(rely_defs NAUTC_PATH="$<TARGET_FILE:nautc>" RELY_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases"
              RELY_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
function(rely_test name label)
  naut_gtest(${name} ${label} SOURCES ${ARGN} DEPS nrt PROPERTIES TIMEOUT 900)
  target_compile_definitions(${name} PRIVATE ${rely_defs})
  add_dependencies(${name} nautc nrt)
endfunction()
rely_test(test_rely_catalogue e2e catalogue_test.cpp)
add_library(rely_enospc_shim SHARED enospc_shim.c)
target_link_libraries(rely_enospc_shim PRIVATE ${CMAKE_DL_LIBS})
rely_test(test_rely_faults e2e faults_test.cpp)
target_compile_definitions(test_rely_faults PRIVATE RELY_SHIM="$<TARGET_FILE:rely_enospc_shim>")
add_dependencies(test_rely_faults rely_enospc_shim)
rely_test(test_rely_restart e2e restart_test.cpp)
rely_test(test_rely_injection e2e injection_test.cpp)
rely_test(test_rely_soak slow soak_test.cpp)
# The .h5 restart check's child process (time limit, crash, finish): unit, no nautc needed. A
# check without a working time limit hangs: the timeout makes that a failure.
naut_gtest(test_rely_child_read unit SOURCES child_read_test.cpp DEPS nrt PROPERTIES TIMEOUT 30)
# runtime/src/io_detail.hpp: the child check's test entries.
target_include_directories(test_rely_child_read PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
