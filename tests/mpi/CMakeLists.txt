# MPI tests (NAUT_WITH_MPI=ON): each runs under mpiexec with 1, 2 and 4 ranks (4 oversubscribed).
set(NAUT_MPI_TEST_ENV
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl=self,vader;OMPI_MCA_pml=ob1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMP_NUM_THREADS=1")

# naut_mpi_test(NAME LABEL SOURCES ... [ARGS ...]): a GoogleTest executable run once per rank
# count as NAME.npN.
function(naut_mpi_test name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE nrt_mpi GTest::gtest)
  target_compile_definitions(${name} PRIVATE NAUT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  naut_warnings(${name})
  foreach(np 1 2 4)
    add_test(NAME ${name}.np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
                     $<TARGET_FILE:${name}> ${ARG_ARGS} ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${name}.np${np} PROPERTIES LABELS "${label};mpi" PROCESSORS ${np}
                         ENVIRONMENT "${NAUT_MPI_TEST_ENV}" TIMEOUT 120)
  endforeach()
endfunction()

naut_mpi_test(test_mpi_unit unit SOURCES main.cpp decomposition_test.cpp halo_test.cpp
              reduce_test.cpp io_test.cpp)
naut_mpi_test(test_mpi_case e2e SOURCES main.cpp case_test.cpp)

# A fatal error on the last rank stops all ranks, printed once with the rank's number.
add_executable(mpi_fatal_probe fatal_probe.cpp)
target_link_libraries(mpi_fatal_probe PRIVATE nrt_mpi)
naut_warnings(mpi_fatal_probe)
foreach(np 1 2 4)
  math(EXPR last "${np} - 1")
  add_test(NAME mpi_fatal_probe.np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
                   $<TARGET_FILE:mpi_fatal_probe> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mpi_fatal_probe.np${np} PROPERTIES LABELS "e2e;mpi" PROCESSORS ${np}
    ENVIRONMENT "${NAUT_MPI_TEST_ENV}" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "fatal_probe: error: rank ${last}: boom: a bad file"
    FAIL_REGULAR_EXPRESSION "boom.*boom")
endforeach()

# A whole MPI case executable in the generated shape (nrt::mpi::run), and the test that runs it
# under mpiexec with 1, 2 and 4 ranks and compares what it wrote (a serial GoogleTest process).
add_executable(mpi_hand_case mpi_hand_case.cpp)
target_link_libraries(mpi_hand_case PRIVATE nrt_mpi)
naut_warnings(mpi_hand_case)
# The same case for the serial runtime (nrt::State, nrt::reduce_*, nrt::run): mpi_hand_case.cpp
# with the codegen diff of runtime/mpi/README.md undone, generated at configure time.
file(READ mpi_hand_case.cpp naut_twin)
string(REPLACE "nrt::mpi::State<Case>" "nrt::State<Case>" naut_twin "${naut_twin}")
string(REPLACE "s.reduce_" "nrt::reduce_" naut_twin "${naut_twin}")
string(REPLACE "bad = s.agree_bad(bad);" "" naut_twin "${naut_twin}")
string(REPLACE "nrt::mpi::run<Case>" "nrt::run<Case>" naut_twin "${naut_twin}")
string(REPLACE "#include <nrt/mpi/run.hpp>" "" naut_twin "${naut_twin}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/serial_twin.cpp CONTENT "${naut_twin}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS mpi_hand_case.cpp)
add_executable(mpi_hand_case_serial ${CMAKE_CURRENT_BINARY_DIR}/serial_twin.cpp)
target_link_libraries(mpi_hand_case_serial PRIVATE nrt MPI::MPI_CXX)
naut_warnings(mpi_hand_case_serial)

add_executable(test_mpi_run run_test.cpp)
target_link_libraries(test_mpi_run PRIVATE nrt GTest::gtest_main)
target_compile_definitions(test_mpi_run PRIVATE NAUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  MPIEXEC="${MPIEXEC_EXECUTABLE}" MPI_HAND_CASE="$<TARGET_FILE:mpi_hand_case>"
  SERIAL_TWIN="$<TARGET_FILE:mpi_hand_case_serial>"
  CHECK_PVD="${CMAKE_CURRENT_SOURCE_DIR}/check_pvd.py")
naut_warnings(test_mpi_run)
add_dependencies(test_mpi_run mpi_hand_case mpi_hand_case_serial)
add_test(NAME test_mpi_run COMMAND test_mpi_run)
set_tests_properties(test_mpi_run PROPERTIES LABELS "e2e;mpi" PROCESSORS 4
                     ENVIRONMENT "${NAUT_MPI_TEST_ENV}" TIMEOUT 180)
