#!/usr/bin/env bash
# README command 1: install what is needed, build Nauticle (Release), then compile and run the
# paper's particle damper case end to end. Prints the case's summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target nautc
out=build/release/examples
mkdir -p "$out"
build/release/bin/nautc examples/particle_damper/particle_damper.ntl -o "$out/particle_damper"
cd "$out"
./particle_damper "$@"
echo "output: $(pwd)/particle_damper_out/ (open particle_damper.pvd in ParaView)"
