#!/usr/bin/env bash
# Builds the PD core's tests without -march=native in build-portable/ (PERISHIP_NATIVE=OFF:
# x86-64's baseline, no AVX2 or FMA), so the bond loop takes its portable one-bond-at-a-time
# path, and runs them (ctest label peri).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build-portable -DCMAKE_BUILD_TYPE=Release -DPERISHIP_NATIVE=OFF -DPERISHIP_BUILD_BENCH=OFF
# The flags must not select the vector loop: no -march=native and no -mavx2 anywhere.
if grep -Eq -- '-march=native|-mavx2|-mfma' build-portable/compile_commands.json; then
  echo "test_portable.sh: build-portable compiles with AVX2 or FMA flags" >&2
  exit 1
fi
cmake --build build-portable -j"$(nproc)" --target test_peri
OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" ctest --test-dir build-portable --output-on-failure -j"$(nproc)" -L '^peri$'
