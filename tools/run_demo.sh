#!/usr/bin/env bash
# The main job: install what is missing, build, run the default case (a Wigley hull at
# 1.5 m/s into a small rubble field, about 1,800 points, a few seconds on 2 cores) and draw its
# ice-load history, the field from above at the end, and the top view by damage with the hull
# and the load below it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
out=${1:-out/rubble_transit}
./build/periship run cases/coupling/rubble_transit.yaml --out "$out" --overwrite
/usr/bin/python3 tools/plot_coupling.py "$out"
/usr/bin/python3 tools/plot_rubble_field.py "$out" --last
/usr/bin/python3 tools/plot_top_view.py "$out"
echo "results: $out/summary.json, $out/results.h5 (+ results.xdmf for ParaView), $out/coupling.png, $out/rubble_field.png," \
     "$out/top_view.png"
