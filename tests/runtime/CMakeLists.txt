# Runtime tests: nrt::io (io/, by rt-io), the header-only core (unit) and hand-written cases in
# the generated shape run as executables (e2e).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()

# A hand-written case, built like a generated one: one source, the runtime headers, libnrt.
function(nrt_hand_case name)
  set(src ${name}.cpp)
  if(name STREQUAL "hand_case_par")
    set(src hand_case.cpp)
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE nrt)
  target_compile_definitions(${name} PRIVATE NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  naut_warnings(${name})
  if(name STREQUAL "hand_case_par")
    target_compile_definitions(${name} PRIVATE NRT_PARALLEL_MIN=0 NRT_PARALLEL_MIN_PAIR=0
      NRT_PARALLEL_MIN_CELLS=0)
  endif()
endfunction()
nrt_hand_case(hand_case)
nrt_hand_case(hand_freefall)
nrt_hand_case(hand_ghosts)
# Benchmark-sized (not run by CTest): NRT_PROFILE=1 ./hand_dem3d --format none
nrt_hand_case(hand_dem3d)
# The same DEM-like case with every loop forced parallel (for the 1-vs-2-threads test).
nrt_hand_case(hand_case_par)

# Pure runtime tests (headers + libnrt), no executables run.
naut_gtest(test_rt_core unit
  SOURCES tensor_test.cpp kernels_test.cpp rng_reduce_test.cpp neighbours_test.cpp
    rebuild_test.cpp parallel_test.cpp
  DEPS nrt)

# The executables' contract, on the hand cases (run as child processes).
naut_gtest(test_rt_e2e e2e SOURCES e2e_test.cpp DEPS nrt)
target_compile_definitions(test_rt_e2e PRIVATE
  HAND_CASE="$<TARGET_FILE:hand_case>" HAND_CASE_PAR="$<TARGET_FILE:hand_case_par>"
  HAND_FREEFALL="$<TARGET_FILE:hand_freefall>" HAND_GHOSTS="$<TARGET_FILE:hand_ghosts>")
add_dependencies(test_rt_e2e hand_case hand_case_par hand_freefall hand_ghosts)

# The shared pair list and the all-pairs lanes (nrt/pair_list.hpp, nrt/pairs.hpp, nrt/rsqrt.hpp).
naut_gtest(test_rt_pairs unit SOURCES pairs_test.cpp verlet_test.cpp rsqrt_test.cpp DEPS nrt)
# For this CPU, as generated code is: on AVX-512 the vrsqrt14pd path, elsewhere its fallback.
set_source_files_properties(rsqrt_test.cpp PROPERTIES COMPILE_OPTIONS "-march=native"
                            SKIP_PRECOMPILE_HEADERS ON)  # the header is built without it
# The pair-list build's AVX-512 distance test (nrt/pair_list_simd.hpp), and the PairList tests
# again through it: built for this CPU, as generated code is (without AVX-512 both are scalar).
naut_gtest(test_rt_pairs_native unit SOURCES pair_list_simd_test.cpp pairs_test.cpp DEPS nrt
  PREFIX native.)
set_target_properties(test_rt_pairs_native PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
target_compile_options(test_rt_pairs_native PRIVATE -march=native)
# Each pair once (nrt/half_pairs.hpp, nrt/half_cells.hpp): the schedules, 1 vs 2 threads, the
# signs at j, the half pair list.
naut_gtest(test_rt_half unit SOURCES half_pairs_test.cpp half_cells_test.cpp DEPS nrt)
set_source_files_properties(half_pairs_test.cpp PROPERTIES COMPILE_OPTIONS "-march=native"
                            SKIP_PRECOMPILE_HEADERS ON)
