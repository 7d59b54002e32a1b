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

# nautc --mpi end to end (nautc_test.cpp): DEM, SPH, gravity and social-force cases compiled by
# nautc for both runtime flavours, run serially and on 1, 2 and 4 ranks, outputs compared.
# NAUT_MPI_TEST_NAUTC: a nautc built from the same source in another (serial) tree, so that this
# tree need not build the compiler (CI: build/ci/bin/nautc); it links that tree's lib/libnrt.a
# and, through NAUTC_MPI_LIB_DIR, this tree's lib/mpi/. Empty: this tree's nautc.
set(NAUT_MPI_TEST_NAUTC "" CACHE FILEPATH "nautc for test_mpi_nautc (empty: build this tree's)")
add_executable(test_mpi_nautc nautc_test.cpp)
target_link_libraries(test_mpi_nautc PRIVATE nrt GTest::gtest_main)
if(NAUT_MPI_TEST_NAUTC)
  set(naut_test_nautc ${NAUT_MPI_TEST_NAUTC})
else()
  set(naut_test_nautc $<TARGET_FILE:nautc>)
  add_dependencies(test_mpi_nautc nautc nrt)
endif()
target_compile_definitions(test_mpi_nautc PRIVATE NAUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  MPIEXEC="${MPIEXEC_EXECUTABLE}" NAUTC="${naut_test_nautc}"
  CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases" EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
naut_warnings(test_mpi_nautc)
# What nautc --mpi links: lib/mpi/{libnrt_mpi,libnrt}.a (the MPI flavour).
add_dependencies(test_mpi_nautc nrt_par nrt_mpi)
add_test(NAME test_mpi_nautc COMMAND test_mpi_nautc)
set_tests_properties(test_mpi_nautc PROPERTIES LABELS "e2e;mpi" PROCESSORS 4 TIMEOUT 900
  ENVIRONMENT "${NAUT_MPI_TEST_ENV};NAUTC_MPI_LIB_DIR=${PROJECT_BINARY_DIR}/lib/mpi")
