naut_gtest(test_codegen unit SOURCES codegen_test.cpp DEPS naut_codegen naut_lower)

# The Verlet list end to end: nautc builds cases/verlet.ntl; restart, threads, reference form.
# The tests share one work directory (each process rebuilds it): never two at once.
naut_gtest(test_verlet_e2e e2e SOURCES verlet_e2e_test.cpp DEPS nrt
  PROPERTIES TIMEOUT 300 RESOURCE_LOCK verlet_work)
target_compile_definitions(test_verlet_e2e PRIVATE
  NAUTC_PATH="$<TARGET_FILE:nautc>"
  VERLET_CASE="${CMAKE_CURRENT_SOURCE_DIR}/cases/verlet.ntl"
  VERLET_WORK="${CMAKE_CURRENT_BINARY_DIR}/verlet_work")
add_dependencies(test_verlet_e2e nautc nrt)

# The half all-pairs loop end to end (cases/half_gravity.ntl): with and without --no-half,
# 1 and 2 threads, a restart. About 10 s (two builds; the runs take milliseconds).
naut_gtest(test_half_e2e e2e SOURCES half_e2e_test.cpp DEPS nrt
  PROPERTIES TIMEOUT 300 RESOURCE_LOCK half_work)
target_compile_definitions(test_half_e2e PRIVATE
  NAUTC_PATH="$<TARGET_FILE:nautc>"
  HALF_CASE="${CMAKE_CURRENT_SOURCE_DIR}/cases/half_gravity.ntl"
  HALF_WORK="${CMAKE_CURRENT_BINARY_DIR}/half_work")
add_dependencies(test_half_e2e nautc nrt)

# Pair invariants end to end (cases/invariants.ntl): over the cells and a Verlet list, with and
# without --no-invariants, 1 and 2 threads: the same bits. Four builds, about 15 s.
naut_gtest(test_invariants_e2e e2e SOURCES invariants_e2e_test.cpp DEPS nrt
  PROPERTIES TIMEOUT 300 RESOURCE_LOCK invariants_work)
target_compile_definitions(test_invariants_e2e PRIVATE
  NAUTC_PATH="$<TARGET_FILE:nautc>"
  INVARIANTS_CASE="${CMAKE_CURRENT_SOURCE_DIR}/cases/invariants.ntl"
  INVARIANTS_WORK="${CMAKE_CURRENT_BINARY_DIR}/invariants_work")
add_dependencies(test_invariants_e2e nautc nrt)
