#!/usr/bin/env bash
# Reruns the measurements behind doc/tuning.md: every mesh at three noise
# levels for the given HPR exponent and confidence weight scales.
# Usage: scripts/parameter_sweep.sh GAMMA SCALES [build folder] [MESH,MESH...] [default|direct]
#   e.g. scripts/parameter_sweep.sh 1 1,0.01
# Without a mesh list, the 16 meshes of the tuning table.
set -euo pipefail
cd "$(dirname "$0")/.."
gamma=${1:?gamma}; scales=${2:?scales}; build=${3:-build}; solver=${5:-default}
meshes=${4:-nefertiti,lion,blade,man,bunny00,anchor,cheese,rotor,bones,elk,camel,horizons,cow,homer,triceratops,turbine}
cmake --build "$build" --target parameter_sweep >/dev/null
for noise in 0 0.005 0.01; do
  "$build/bin/parameter_sweep" "$meshes" "$noise" 30000 "$gamma" "$scales" "$solver"
done
