#!/usr/bin/env bash
# The main job: install what is missing, build, run the default case (the paper's uniaxial
# compression test, about half a minute on 2 cores) and draw its stress-strain curve.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
out=${1:-out/compression}
./build/periship run cases/calibration/compression.yaml --out "$out" --overwrite
/usr/bin/python3 tools/plot_load_curve.py "$out"
echo "results: $out/summary.json, $out/results.h5 (+ results.xdmf for ParaView), $out/load_curve.png"
