#!/usr/bin/env bash
# Renders the pictures of the user manual (doc/images/) with the package's own
# tool, orient_points --render, on CGAL's kitten scan (libcgal-demo).
# Usage: scripts/render_doc_figures.sh [build folder, default: build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

bash scripts/install_dependencies.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target orient_points --parallel 2

scan="$build/cgal_data/data/points_3/kitten.xyz"
tool="$build/bin/orient_points"
work="$build/doc_figures"
mkdir -p "$work" doc/images

# Figure "kitten": jet normals (k = 18) as estimated, then oriented by each method.
"$tool" "$scan" -o "$work/unoriented.ply" --method none --quiet --render doc/images/kitten_unoriented.png
"$tool" "$scan" -o "$work/cv.ply" --quiet --render doc/images/kitten_contraction_visibility.png
"$tool" "$scan" -o "$work/mst.ply" --method mst --quiet --render doc/images/kitten_mst.png
# The package description's picture.
"$tool" "$scan" -o "$work/cv.ply" --quiet --size 260x260 --render doc/images/kitten_contraction_visibility_small.png

echo "Pictures in $(pwd)/doc/images"
