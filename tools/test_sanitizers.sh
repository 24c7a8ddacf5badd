#!/usr/bin/env bash
# Builds the bad-input and hard-case tests with AddressSanitizer and UndefinedBehaviorSanitizer
# in build-asan/ (PERISHIP_SANITIZE) and runs them (ctest labels input and hard); any report
# fails the run (-fno-sanitize-recover=undefined, and ASan always aborts).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPERISHIP_SANITIZE=ON -DPERISHIP_BUILD_BENCH=OFF
cmake --build build-asan -j"$(nproc)" --target periship test_input test_hard
# Stack traces in the reports; leaks are checked too (ASan's default on Linux).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -L '^(input|hard)$'
