naut_gtest(test_codegen unit SOURCES codegen_test.cpp DEPS naut_codegen naut_lower)

# An end-to-end codegen test: nautc builds cases/<CASE>.ntl and the executables run. The test
# reads NAUTC_PATH, <PREFIX>_CASE and <PREFIX>_WORK (its work directory, which each of its test
# processes rebuilds: never two at once, hence the lock).
function(codegen_e2e target source case prefix)
  naut_gtest(${target} e2e SOURCES ${source} DEPS nrt
    PROPERTIES TIMEOUT 300 RESOURCE_LOCK ${target}_work)
  target_compile_definitions(${target} PRIVATE
    NAUTC_PATH="$<TARGET_FILE:nautc>"
    ${prefix}_CASE="${CMAKE_CURRENT_SOURCE_DIR}/cases/${case}.ntl"
    ${prefix}_WORK="${CMAKE_CURRENT_BINARY_DIR}/${target}_work")
  add_dependencies(${target} nautc nrt)
endfunction()

# The Verlet list (cases/verlet.ntl): restart, threads, reference form.
codegen_e2e(test_verlet_e2e verlet_e2e_test.cpp verlet VERLET)
# The half all-pairs loop (cases/half_gravity.ntl): with and without --no-half, 1 and 2
# threads, a restart. About 10 s (two builds; the runs take milliseconds).
codegen_e2e(test_half_e2e half_e2e_test.cpp half_gravity HALF)
# Neighbour passes that visit each pair once (cases/half_cells.ntl and a variant with a
# lopsided pass): with and without --no-half, 1 and 2 threads, a restart. Four builds, ~20 s.
codegen_e2e(test_half_cells_e2e half_cells_e2e_test.cpp half_cells HALF_CELLS)
# Pair invariants (cases/invariants.ntl): over the cells and a Verlet list, with and without
# --no-invariants, 1 and 2 threads: the same bits. Four builds, about 15 s.
codegen_e2e(test_invariants_e2e invariants_e2e_test.cpp invariants INVARIANTS)
