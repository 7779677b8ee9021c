#!/usr/bin/env bash
# Builds voxray and runs the whole test suite: unit and render tests (ctest), then each fuzz
# target for a few seconds when clang is present. Exit status is non-zero on any failure.
#   VOXRAY_SANITIZE=1 scripts/test.sh   builds and tests under ASan+UBSan in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

build=build-test
flags=(-DCMAKE_BUILD_TYPE=Release)
if [ "${VOXRAY_SANITIZE:-0}" = 1 ]; then
  build=build-asan
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOXRAY_SANITIZE=ON)
fi
jobs=$(nproc)
cmake -S . -B "$build" -G Ninja "${flags[@]}" -DVOXRAY_BUILD_BENCH=ON
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"

if [ -x scripts/run-fuzzers.sh ] && command -v clang++ >/dev/null; then
  bash scripts/run-fuzzers.sh "${VOXRAY_FUZZ_SECONDS:-5}"
fi
