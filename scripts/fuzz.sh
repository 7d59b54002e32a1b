#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and fuzzes each for a while.
#   scripts/fuzz.sh [--seconds N] [--target T] [--jobs J] [--build DIR] [--max-len BYTES] [--with-h5]
# T is one of ntl, xml, points, snapshot (default: all). N is per target (default 60; CI uses
# --seconds 45 for about three minutes in all). The corpus grows in DIR/corpus/T (seeded from
# the tree by fuzz_seeds each run); crashes, hangs and sanitizer reports land in DIR/artifacts/T
# and make the script exit 1. Copy each into tests/fuzz/regressions/T/ once it is fixed.
# fuzz_snapshot reads every input as VTK unless --with-h5: libhdf5 1.10 itself crashes on some
# corrupted .h5 files (tests/fuzz/known_crashes/), which would stop the run at once.
# Long run (docs/reliability.md): scripts/fuzz.sh --seconds 3600
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=60
targets="ntl xml points snapshot"
jobs=2
max_len=16384
with_h5=0
build="$root/build/fuzz"
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --target) targets=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --max-len) max_len=$2; shift 2 ;;
    --with-h5) with_h5=1; shift ;;
    --build) build=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1'" >&2; exit 1 ;;
  esac
done
mkdir -p "$build"
build=$(cd "$build" && pwd)
for t in $targets; do
  case "$t" in ntl|xml|points|snapshot) ;; *) echo "fuzz.sh: unknown target '$t'" >&2; exit 1 ;; esac
done

# ANTLR 4.9's misc/InterpreterDataReader.h does not compile with clang (a const member makes
# dfa::Vocabulary's default constructor deleted); nothing here uses it, so a shadow copy of
# antlr4-runtime.h without that one include comes first on the include path (-I before -isystem).
shadow="$build/antlr4-shadow"
mkdir -p "$shadow"
grep -v 'misc/InterpreterDataReader.h' /usr/include/antlr4-runtime/antlr4-runtime.h >"$shadow/antlr4-runtime.h"
san="-I$shadow -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" -DNAUT_FUZZ=ON >/dev/null
bins=""
for t in $targets; do bins="$bins fuzz_$t"; done
ninja -C "$build" -j "$jobs" fuzz_seeds $bins

[ "$with_h5" = 1 ] || export NAUT_FUZZ_NO_H5=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
seeds="$build/seeds"
rm -rf "$seeds"
"$build/bin/fuzz_seeds" "$seeds"
status=0
summary=""
for t in $targets; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz_$t.log"
  echo "fuzz.sh: fuzzing $t for ${seconds}s (log: $log)"
  set +e
  "$build/bin/fuzz_$t" "$corpus" "$seeds/$t" "$root/tests/fuzz/regressions/$t" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
    -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  if [ $rc -ne 0 ]; then
    status=1
    summary="$summary$t: FAILED (exit $rc) after ${execs:-?} executions; see $log and $artifacts\n"
  else
    summary="$summary$t: ${execs:-?} executions in ${seconds}s, no crash, hang or sanitizer report\n"
  fi
done
printf "fuzz.sh results:\n$summary"
exit $status
