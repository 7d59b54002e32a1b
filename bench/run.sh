#!/usr/bin/env bash
# bench/run.sh — Nauticle's benchmarks against LIGGGHTS, PySPH and hand-written C++ loops (bench/hand), in one command.
#
#   bench/run.sh [--quick] [--cases a,b,...] [--runs N] [--out FILE.md] [--nautc PATH]
#                [--no-peers] [--no-install] [--list]
#
# 1. Builds nautc (Release, -j2) in build/bench-release unless --nautc names one.
# 2. Installs the peers with apt (Debian's liggghts and python3-pysph; root only, idempotent), unless
#    --quick, --no-peers or --no-install; a peer that cannot be installed is left out with a note.
# 3. Runs bench/bench.py: builds the cases with nautc, runs each (3 times, --quick once), prints the
#    table and writes it as Markdown to build/bench/results-DATE.md (or --out).
# --cases takes names, groups (dem, sph, gravity, paper, sweep, hand, build) or patterns; --list shows them.
# --quick: small sizes, few steps, one run, no PySPH (about a minute on a quiet machine; for CI).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/bench-release"
py=/usr/bin/python3
nautc=""
quick=0
install=1
peers=1
args=()

while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1; args+=(--quick) ;;
    --cases|--runs|--out|--work) args+=("$1" "$2"); shift ;;
    --nautc) nautc="$2"; shift ;;
    --no-peers) peers=0; args+=(--no-peers) ;;
    --no-install) install=0 ;;
    --list) args+=(--list) ;;
    -h|--help) sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
  shift
done

if [[ ! -x $py ]]; then
  echo "run.sh: $py is needed (Debian's python3)" >&2
  exit 1
fi

# ---- nautc
if [[ -z $nautc ]]; then
  if [[ ! -f $build/build.ninja ]]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNAUT_BUILD_TESTS=OFF >/dev/null
  fi
  echo "run.sh: building nautc in $build (ninja -j2 nautc)"
  if ! ninja -C "$build" -j2 nautc >"$build/bench-ninja.log" 2>&1; then
    tail -20 "$build/bench-ninja.log" >&2
    echo "run.sh: nautc did not build (log: $build/bench-ninja.log); --nautc PATH uses another" >&2
    exit 1
  fi
  tail -1 "$build/bench-ninja.log"
  nautc="$build/bin/nautc"
fi
[[ -x $nautc ]] || { echo "run.sh: no nautc at $nautc" >&2; exit 1; }

# ---- peers
notes=()
install_peer() {  # package: installs it when missing and we may; prints nothing on success
  local pkg=$1
  # (grep without -q reads all its input: under pipefail, grep -q exiting at the first match
  # kills the writer with SIGPIPE and the pipeline fails: apt-cache policy did, every time)
  if dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep "install ok installed" >/dev/null; then
    return 0
  fi
  if [[ $install -eq 0 || $quick -eq 1 ]]; then
    notes+=("$pkg is not installed (not installing in this mode)")
    return 1
  fi
  if [[ $(id -u) -ne 0 ]]; then
    notes+=("$pkg is not installed and installing it needs root")
    return 1
  fi
  if ! apt-cache policy "$pkg" 2>/dev/null | grep 'Candidate: [0-9]' >/dev/null; then
    apt-get update -qq >/dev/null 2>&1 || true
  fi
  if ! apt-cache policy "$pkg" 2>/dev/null | grep 'Candidate: [0-9]' >/dev/null; then
    notes+=("$pkg is not available from apt here")
    return 1
  fi
  echo "run.sh: installing $pkg with apt"
  if ! DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 install -y -qq \
      --no-install-recommends "$pkg" >/dev/null; then
    notes+=("apt-get install $pkg failed")
    return 1
  fi
}
if [[ $peers -eq 1 ]]; then
  install_peer liggghts || true
  install_peer python3-pysph || true
fi
# GNU time measures peak memory (without it, bench.py falls back to wait4, whose figure never
# drops below Python's own ~12 MiB).
[[ -x /usr/bin/time ]] || install_peer time || true

note_args=()
for n in "${notes[@]+"${notes[@]}"}"; do note_args+=(--peer-note "$n"); done
cd "$root/bench"
exec "$py" "$root/bench/bench.py" --nautc "$nautc" "${args[@]+"${args[@]}"}" "${note_args[@]+"${note_args[@]}"}"
