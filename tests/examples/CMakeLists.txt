# The examples (examples/*/) and the tutorial (docs/tutorial.md) through the real nautc:
#   test_examples       (e2e)  each example compiles and runs a few steps with output off; the
#                              tutorial's code blocks pass `nautc check`; the paper's XML forms import
#                              to cases that run like the hand-written ones; the Cahn–Hilliard
#                              case's sph.L0 on its sphere has the surface Laplacian's scale (one
#                              more small compile, about 6 s).
#   test_example_figures (e2e) each example's README "Run" block, carried out as written in a
#                              fresh copy, draws the figure the README shows (about 40 s of runs).
#   test_examples_slow  (slow) each paper case runs to its end; its qualitative result is computed
#                              from the output files.
# The tests share one nautc build cache (work/cache), so every compile after the first is a hit.
set(NAUT_EXAMPLES_DEFS
  NAUTC_PATH="$<TARGET_FILE:nautc>"
  EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  TUTORIAL_MD="${PROJECT_SOURCE_DIR}/docs/tutorial.md"
  EXAMPLES_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")

naut_gtest(test_examples e2e
  SOURCES example_util.cpp examples_test.cpp tutorial_test.cpp import_test.cpp
          sphere_operators_test.cpp
  DEPS nrt PROPERTIES TIMEOUT 300)
target_compile_definitions(test_examples PRIVATE ${NAUT_EXAMPLES_DEFS})
add_dependencies(test_examples nautc nrt)

naut_gtest(test_example_figures e2e
  SOURCES example_util.cpp figures_test.cpp
  DEPS nrt PROPERTIES TIMEOUT 900)
target_compile_definitions(test_example_figures PRIVATE ${NAUT_EXAMPLES_DEFS})
add_dependencies(test_example_figures nautc nrt)

naut_gtest(test_examples_slow slow
  SOURCES example_util.cpp paper_cases_test.cpp
  DEPS nrt PROPERTIES TIMEOUT 1800)
target_compile_definitions(test_examples_slow PRIVATE ${NAUT_EXAMPLES_DEFS})
add_dependencies(test_examples_slow nautc nrt)
