#!/usr/bin/env bash
# Build and run the test suite (GoogleTest through ctest); fails when a test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
# ctest runs nproc tests at once: one OpenMP thread per test keeps the cores from being
# oversubscribed (spinning OpenMP threads on a busy core slow the long calibration runs 2-3x).
# Tests that compare thread counts pass --threads or set them themselves.
OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" ctest --test-dir build --output-on-failure -j"$(nproc)"
