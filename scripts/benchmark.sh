#!/usr/bin/env bash
# Runs the benchmark against mst_orient_normals and Open3D: installs what is
# missing (Debian's python3-open3d included), builds it in Release, runs it.
# Usage: scripts/benchmark.sh [--quick] [--large]
#   --quick  a few minutes, Markdown tables on stdout, no file written
#   (none)   about 35-45 min; writes doc/benchmark_results.md, its plots and pictures
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh python3-open3d
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)" --target orientation_benchmark
build/bin/orientation_benchmark "$@"
