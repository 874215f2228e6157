#!/usr/bin/env bash
# foilcat benchmarks (figures to compare within one run; machines are shared,
# so every figure is CPU time, the least of several repetitions where it is
# short):
#  1. through the C master, each solver on a calm straight run, the waves
#     scenario, a bare-hull turning circle at Fn 0.3, a 20/20 zigzag,
#     L-foils flying and the waves scenario in a 30-component JONSWAP sea:
#     right-hand-side evaluations, CPU time, real time factor
#     (simulated s per CPU s); then fmi2Instantiate of a first and, beside
#     it, a second instance of the same configuration: CPU time and heap;
#  2. the cost of one evaluation of the hull pressure integration, calm and
#     in the paper's regular wave, for hulls of about 1k, 4k, 16k, 64k and
#     100k facets written by fc_hullgen, against a streaming lower-bound
#     pass measured in the same run (fc_hydrobench).
#
#   benchmark/bench.sh [--quick] [extra foilcat options, for part 1]
#
# --quick: the same program with part 2 cut down (the 1k, 4k and 16k hulls,
# 64 evaluations, one repetition), to check that it runs; its figures are
# the noisier for it.
set -euo pipefail
HYDRO_OPTS=()
SIZES=(1000 4000 16000 64000 100000)
if [ "${1:-}" = "--quick" ]; then
  shift
  HYDRO_OPTS=(--evals 64 --repeat 1)
  SIZES=(1000 4000 16000)
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/tools/setup.sh" >&2
BIN="$ROOT/build/bin"

echo "== the scenarios with each solver, and instantiation"
"$BIN/foilcat" bench "$@"
echo

TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
meshes=()
for n in "${SIZES[@]}"; do
  "$BIN/fc_hullgen" --facets "$n" --out "$TMP/hull_$n.stl" > /dev/null
  meshes+=("$TMP/hull_$n.stl")
done
echo "== hull pressure integration"
"$BIN/fc_hydrobench" "${HYDRO_OPTS[@]}" "${meshes[@]}"
