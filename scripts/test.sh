#!/usr/bin/env bash
# Sets up a fresh machine, builds everything in Release and runs the whole test
# suite with ctest. Usage: scripts/test.sh [build folder, default: build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bash scripts/install_dependencies.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build "$build" --parallel "$(nproc)"
ctest --test-dir "$build" --output-on-failure --timeout 1500
