#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and fuzzes each for a while.
#   scripts/fuzz.sh [--seconds N] [--target "T ..."] [--jobs J] [--parallel P] [--build DIR]
#                   [--max-len BYTES] [--no-h5] [--seed S] [--entropic 0|1] [--no-build]
# T is one of ntl, xml, points, snapshot (default: all). N is per target (default 60). P targets
# run at once (default 1; CI runs 2 on its 2 cores). DIR (default build/fuzz) is configured like the
# `ci-asan` preset (clang, ASan + UBSan + -fsanitize=fuzzer-no-link, NAUT_FUZZ=ON) unless it is
# already a NAUT_FUZZ=ON tree, which is reused as it is (CI passes build/ci-asan). The corpus grows
# in DIR/corpus/T (seeded from the tree by fuzz_seeds each run); crashes, hangs and sanitizer
# reports land in DIR/artifacts/T and make the script exit 1. Copy each into
# tests/fuzz/regressions/T/ once it is fixed.
# fuzz_snapshot reads odd-first-byte inputs as .h5; read_snapshot checks each .h5 in a forked
# child (libhdf5 1.10 crashes on some corrupted files), which costs a fork per .h5 input: --no-h5
# reads every input as VTK instead.
# S fixes libFuzzer's random seed (CI passes 1, so a clean clone explores the same inputs each
# run and a finding reproduces; the default is a fresh seed per run). A failure prints the
# offending input as base64 and the log's report, so it is not lost with a CI machine.
# --entropic 0|1 sets libFuzzer's entropic schedule for every target (default: off for ntl, where
# its bookkeeping cost half the CPU, on for the others). ntl inputs are at most 8 KiB by default.
# --no-build runs DIR's binaries as they are (no ninja: e.g. while DIR builds other targets).
# Long run (docs/reliability.md): scripts/fuzz.sh --seconds 3600
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=60
targets="ntl xml points snapshot"
jobs=2
parallel=1
max_len=""  # per target unless --max-len: see default_max_len
no_h5=0
seed=0
entropic=default
no_build=0
build="$root/build/fuzz"
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --target) targets=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --parallel) parallel=$2; shift 2 ;;
    --max-len) max_len=$2; shift 2 ;;
    --no-h5) no_h5=1; shift ;;
    --seed) seed=$2; shift 2 ;;
    --entropic) entropic=$2; shift 2 ;;
    --no-build) no_build=1; shift ;;
    --with-h5) shift ;;  # the default now
    --build) build=$2; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1'" >&2; exit 1 ;;
  esac
done
mkdir -p "$build"
build=$(cd "$build" && pwd)
for t in $targets; do
  case "$t" in ntl|xml|points|snapshot) ;; *) echo "fuzz.sh: unknown target '$t'" >&2; exit 1 ;; esac
done
case "$entropic" in default|0|1) ;; *) echo "fuzz.sh: --entropic takes 0 or 1" >&2; exit 1 ;; esac

# The ANTLR header shadow clang needs is made by tests/fuzz/CMakeLists.txt (NAUT_FUZZ=ON).
if ! grep -q '^NAUT_FUZZ:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
  cmake --preset ci-asan -S "$root" -B "$build" >/dev/null
fi
bins=""
for t in $targets; do bins="$bins fuzz_$t"; done
[ "$no_build" = 1 ] || ninja -C "$build" -j "$jobs" fuzz_seeds $bins

[ "$no_h5" = 1 ] && export NAUT_FUZZ_NO_H5=1
# A 1 GiB main-thread stack: the ntl and xml targets then parse on the fuzzer's own thread instead
# of handing every input to a big-stack worker thread (tests/fuzz/fuzz_common.hpp).
ulimit -s 1048576 2>/dev/null || true
# A 64 MiB quarantine (default 256): freed memory is reused sooner, a third less CPU per input.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:quarantine_size_mb=64}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
seeds="$build/seeds"
rm -rf "$seeds"
"$build/bin/fuzz_seeds" "$seeds"

# The longest input libFuzzer makes: 8 KiB for ntl (the front end is linear in the input and 90 % of
# the .ntl seeds are under 1.8 KiB; 8 KiB still reaches the parser's operator limit), 16 KiB else.
default_max_len() { if [ "$1" = ntl ]; then echo 8192; else echo 16384; fi; }
# libFuzzer's entropic schedule updates a frequency per feature per input: for fuzz_ntl (~46 000
# features) that bookkeeping was 42 % of the CPU (perf), the front end itself 15 %. -entropic=0
# gives ~2x the executions per CPU second at the same coverage (docs/reliability.md, session 4).
# --entropic 0|1 sets it for every target.
fuzz_flags() {
  case "$entropic" in
    default) if [ "$1" = ntl ]; then echo -entropic=0; fi ;;
    *) echo "-entropic=$entropic" ;;
  esac
}

# libFuzzer's per-input time limit. fuzz_snapshot waits for the forked .h5 child, which
# read_snapshot itself kills after 60 s (plus 1 s per 4 MiB: child_read_bound_ms) and reports as
# "timed out": a libhdf5 hang on a corrupted file is that clean error, so the parent gets 75 s.
default_timeout() {
  if [ "$1" = snapshot ] && [ "$no_h5" = 0 ]; then echo 75; else echo 10; fi
}

# One target: libFuzzer on the persistent corpus + the seeds + the regression inputs.
fuzz_one() {
  local t=$1
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t"
  rm -f "$build/artifacts/$t/child-report.txt"  # not an earlier run's
  # fuzz_snapshot keeps here the ASan report of an .h5 child whose fault it calls ours.
  NAUT_FUZZ_CHILD_REPORT="$build/artifacts/$t/child-report.txt" \
  "$build/bin/fuzz_$t" "$build/corpus/$t" "$seeds/$t" "$root/tests/fuzz/regressions/$t" \
    -max_total_time="$seconds" -timeout="$(default_timeout "$t")" -rss_limit_mb=2048 -max_len="${max_len:-$(default_max_len "$t")}" \
    -seed="$seed" $(fuzz_flags "$t") -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" >"$build/fuzz_$t.log" 2>&1
}

declare -A pid_of rc_of
running=0
for t in $targets; do
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  echo "fuzz.sh: fuzzing $t for ${seconds}s (log: $build/fuzz_$t.log)"
  fuzz_one "$t" &
  pid_of[$t]=$!
  running=$((running + 1))
done
for t in $targets; do
  set +e
  wait "${pid_of[$t]}"
  rc_of[$t]=$?
  set -e
done

status=0
summary=""
for t in $targets; do
  log="$build/fuzz_$t.log"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  if [ "${rc_of[$t]}" -ne 0 ]; then
    status=1
    summary="$summary$t: FAILED (exit ${rc_of[$t]}) after ${execs:-?} executions; see $log and $build/artifacts/$t\n"
    echo "fuzz.sh: $t failed; the end of its log:"
    grep -v '^ *#[0-9]* 0x[0-9a-f]* in fuzzer::' "$log" | tail -n 40
    if [ -f "$build/artifacts/$t/child-report.txt" ]; then
      echo "fuzz.sh: the .h5 child's ASan report:"
      grep -E '^==|^ +#[0-9]+ |by thread|is located' "$build/artifacts/$t/child-report.txt" | head -n 80
    fi
    for a in "$build/artifacts/$t"/*; do
      [ -f "$a" ] || continue
      [ "$(basename "$a")" = child-report.txt ] && continue
      echo "fuzz.sh: input $(basename "$a") as base64 (base64 -d > input; bin/fuzz_$t input):"
      head -c 16384 "$a" | base64
    done
  else
    summary="$summary$t: ${execs:-?} executions in ${seconds}s, no crash, hang or sanitizer report\n"
  fi
done
printf "fuzz.sh results:\n$summary"
exit $status
