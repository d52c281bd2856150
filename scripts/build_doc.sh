#!/usr/bin/env bash
# Builds the package manual (user manual, package description, reference
# manual, examples) with Doxygen into BUILD/doc/html and fails on any Doxygen
# warning (undocumented parameters, broken references, missing images...).
# Usage: scripts/build_doc.sh [build folder, default: build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out="$build/doc"

bash scripts/install_dependencies.sh doxygen
mkdir -p "$out"
rm -rf "$out/html"
log="$out/doxygen_warnings.log"

# The benchmark's results page is generated (benchmark/orientation_benchmark.cpp
# writes doc/benchmark_results.md); until it is committed, a placeholder page
# of the same name stands in for it.
overrides=()
input_sed="s|^\$||"
if [ ! -f doc/benchmark_results.md ]; then
  placeholder="$(pwd)/$out/placeholder"
  mkdir -p "$placeholder"
  cat > "$placeholder/benchmark_results.md" <<'EOF'
# Benchmark: orient_by_contraction_visibility against mst_orient_normals and Open3D

Not generated yet: `build/bin/orientation_benchmark` writes this page
(`doc/benchmark_results.md`) and its plots; commit them and rebuild the manual.
EOF
  input_sed="s|doc/benchmark_results.md|$placeholder/benchmark_results.md|"
  overrides+=("STRIP_FROM_PATH += $placeholder")
  echo "build_doc: doc/benchmark_results.md not found, using a placeholder page"
fi

{
  sed "$input_sed" doc/Doxyfile
  echo "OUTPUT_DIRECTORY = $out"
  echo "WARN_LOGFILE = $log"
  echo "WARN_AS_ERROR = FAIL_ON_WARNINGS"
  for o in "${overrides[@]+"${overrides[@]}"}"; do echo "$o"; done
} | doxygen - && status=0 || status=$?

if [ -s "$log" ]; then
  echo "build_doc: Doxygen warnings:" >&2
  cat "$log" >&2
  exit 1
fi
if [ "$status" -ne 0 ] || [ ! -f "$out/html/index.html" ]; then
  echo "build_doc: Doxygen failed (exit status $status)" >&2
  exit 1
fi
echo "Manual: $(pwd)/$out/html/index.html"
