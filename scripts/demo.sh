#!/usr/bin/env bash
# Demo: orients the normals of a real scan (CGAL's kitten.xyz, 5210 points)
# with the paper's method and with CGAL's minimum spanning tree, and writes
# for each the oriented points, a Poisson mesh and a picture into demo_output/;
# then the same two on CGAL's building scan, where they differ (pictures).
# Usage: scripts/demo.sh [build folder, default: build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=demo_output

bash scripts/install_dependencies.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target orient_points --parallel "$(nproc)"

data="$build/cgal_data/data"
scan="$data/points_3/kitten.xyz"
if [ ! -f "$scan" ]; then
  echo "demo: $scan not found (CGAL's data comes with the Debian package libcgal-demo)" >&2
  exit 1
fi
mkdir -p "$out"
tool="$build/bin/orient_points"

# The scan's own normals are ignored: jet fitting estimates unoriented ones.
echo "== contraction-visibility (the paper's method)"
"$tool" "$scan" -o "$out/kitten_contraction_visibility.ply" --confidence \
  --reconstruct "$out/kitten_contraction_visibility.off" \
  --render "$out/kitten_contraction_visibility.png"
echo "== mst (CGAL::mst_orient_normals)"
"$tool" "$scan" -o "$out/kitten_mst.ply" --method mst \
  --reconstruct "$out/kitten_mst.off" \
  --render "$out/kitten_mst.png"
echo "== unoriented jet normals, for comparison (--method none)"
"$tool" "$scan" -o "$out/kitten_unoriented.ply" --method none \
  --render "$out/kitten_unoriented.png"

# A scan where the two orienters differ: CGAL's building scan (100,000 points), pictures only.
building="$data/points_3/building.ply"
for method in contraction-visibility mst; do
  echo "== building.ply, $method"
  "$tool" "$building" -o "$out/building_${method//-/_}.ply" --method "$method" --view 1,1,1 \
    --render "$out/building_${method//-/_}.png"
done

echo
echo "Results in $(pwd)/$out:"
for f in "$out"/kitten_* "$out"/building_*; do
  echo "  $f"
done
echo "Pictures: orange = normal towards the eye, black = normal away from it (wrong on a closed surface)."
