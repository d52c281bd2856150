#!/usr/bin/env bash
# Renders the pictures of the user manual (doc/images/) with the package's own
# tool, orient_points --render, on CGAL's kitten scan (libcgal-demo).
# Usage: scripts/render_doc_figures.sh [build folder, default: build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}

bash scripts/install_dependencies.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target orient_points method_stages --parallel 2

scan="$build/cgal_data/data/points_3/kitten.xyz"
tool="$build/bin/orient_points"
work="$build/doc_figures"
mkdir -p "$work" doc/images

# Figure "kitten": jet normals (k = 18) as estimated, then oriented by each method.
"$tool" "$scan" -o "$work/unoriented.ply" --method none --quiet --render doc/images/kitten_unoriented.png
"$tool" "$scan" -o "$work/cv.ply" --quiet --render doc/images/kitten_contraction_visibility.png
"$tool" "$scan" -o "$work/mst.ply" --method mst --quiet --render doc/images/kitten_mst.png
# Figure "building": a scan where the two orienters differ (CGAL's building.ply, jet normals).
building="$build/cgal_data/data/points_3/building.ply"
for method in contraction-visibility mst; do
  "$tool" "$building" -o "$work/building.ply" --method "$method" --quiet --view 1,1,1 --size 400x400 \
    --render "doc/images/building_${method//-/_}.png"
done
# The package description's picture.
"$tool" "$scan" -o "$work/cv.ply" --quiet --size 260x260 --render doc/images/kitten_contraction_visibility_small.png

# Figure "stages" (the paper's Fig. 2): CGAL's man model, 30,000 points, PCA normals.
"$build/bin/method_stages" man 30000 0 "$work"
for stage in input contracted voted first_smoothing output; do
  "$tool" "$work/stage_$stage.pwn" -o "$work/rendered_$stage.ply" --normals input --method none --quiet \
    --size 300x360 --view 0,-1,0.2 --up 0,0,1 --render "doc/images/stages_$stage.png"
done

echo "Pictures in $(pwd)/doc/images"
