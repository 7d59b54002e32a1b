#!/usr/bin/env bash
# README command 2: install what is needed, build, and run the whole test suite with CTest.
#   bash scripts/test.sh              release build (warnings as errors) + format check + all tests
#   NAUT_ASAN=1 bash scripts/test.sh  also the unit/golden tests under clang ASan + UBSan and a short
#                                     fuzz run of the libFuzzer targets (CI does this)
#   NAUT_MPI=1 bash scripts/test.sh   also the MPI layer (installs Open MPI and parallel HDF5; CI does this)
#   NAUT_LABELS=unit bash scripts/test.sh   only tests with that CTest label (unit|golden|e2e|slow)
set -euo pipefail
cd "$(dirname "$0")/.."
NAUTICLE_WITH_MPI="${NAUT_MPI:-0}" bash scripts/install-deps.sh

jobs=$(nproc)
labels=(-LE slow)
[[ -n "${NAUT_LABELS:-}" ]] && labels=(-L "$NAUT_LABELS")

bash scripts/check-format.sh

cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs" "${labels[@]}"

if [[ "${NAUT_ASAN:-0}" == 1 ]]; then
  # clang with ASan + UBSan, the whole tree also instrumented for libFuzzer (a tree left by the
  # old gcc preset is started afresh).
  if [[ -f build/ci-asan/CMakeCache.txt ]] && ! grep -q '^NAUT_FUZZ:BOOL=ON' build/ci-asan/CMakeCache.txt; then
    rm -rf build/ci-asan
  fi
  cmake --preset ci-asan >/dev/null
  # Only what this pass runs: the unit and golden suites and the fuzz targets (tests/CMakeLists.txt).
  cmake --build --preset ci-asan -j "$jobs" --target naut_sanitized
  # The sanitizer pass covers the compiler and runtime tests; e2e cases are compiled
  # by nautc itself and are checked under the release build.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --preset ci-asan -j "$jobs" -L "unit|golden"
  # A short fuzz run in the same tree: the four libFuzzer targets, NAUT_FUZZ_SECONDS each (default
  # 20), two at a time: about 55 s (docs/reliability.md has the CI budget). A fixed seed
  # (NAUT_FUZZ_SEED, default 1): a clean clone explores the same inputs every run, so CI does not
  # fail at random; the long runs of docs/reliability.md use fresh seeds to find new inputs.
  bash scripts/fuzz.sh --build build/ci-asan --seconds "${NAUT_FUZZ_SECONDS:-20}" \
    --jobs "$jobs" --parallel "$jobs" --seed "${NAUT_FUZZ_SEED:-1}"
fi

if [[ "${NAUT_MPI:-0}" == 1 ]]; then
  # The MPI layer (runtime/mpi, tests/mpi) against Open MPI and parallel HDF5, in its own build
  # tree: only its targets and what they need are built (for test_mpi_nautc the MPI flavour
  # lib/mpi/{libnrt,libnrt_mpi}.a; its nautc is the ci tree's, built above from the same source);
  # ranks 1, 2 and 4.
  cmake --preset ci-mpi -DNAUT_MPI_TEST_NAUTC="$PWD/build/ci/bin/nautc" >/dev/null
  cmake --build --preset ci-mpi -j "$jobs" --target \
    test_mpi_unit test_mpi_case test_mpi_run mpi_fatal_probe mpi_hand_case mpi_hand_case_serial \
    test_mpi_nautc
  ctest --preset ci-mpi -L mpi
fi
