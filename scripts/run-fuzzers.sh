#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/ and runs each for SECONDS (default 60),
# seeded with tests/data/malformed and the valid seeds of tests/fuzz/make_seeds.py. Exits
# non-zero when any fuzzer finds a crash, leak, timeout or sanitizer report; the reproducer is
# left in build-fuzz/fuzz-artifacts/ (re-run: build-fuzz/tests/fuzz/<fuzzer> <file>).
#   scripts/run-fuzzers.sh [SECONDS] [FUZZER...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
build=build-fuzz
jobs=${VOXRAY_FUZZ_JOBS:-$(nproc)}

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DVOXRAY_FUZZ=ON -DVOXRAY_BUILD_TESTS=OFF -DVOXRAY_BUILD_BENCH=OFF -DVOXRAY_NATIVE=OFF >/dev/null
cmake --build "$build" --target voxray_fuzzers -j "$jobs"

seeds="$build/fuzz-seeds"
rm -rf "$seeds"
python3 tests/fuzz/make_seeds.py "$seeds"
mkdir -p "$build/fuzz-artifacts"

if [ $# -gt 0 ]; then
  fuzzers=("$@")
else
  mapfile -t fuzzers < <(cd "$build/tests/fuzz" && ls fuzz_* 2>/dev/null | sort)
fi
failed=()
for name in "${fuzzers[@]}"; do
  exe="$build/tests/fuzz/$name"
  [ -x "$exe" ] || { echo "run-fuzzers: no fuzzer $exe" >&2; failed+=("$name"); continue; }
  corpus="$build/fuzz-corpus/$name"
  mkdir -p "$corpus"
  extra=()
  [ -d "$seeds/$name" ] && extra+=("$seeds/$name")
  # The scene parser starts from the example scenes and the malformed-scene corpus.
  [ "$name" = fuzz_scene ] && extra+=(scenes tests/data/malformed-scenes tests/data/malformed-mill)
  [ "$name" = fuzz_transform ] && extra+=(tests/data/malformed-transforms)
  [ "$name" = fuzz_dicom ] && extra+=(tests/data/malformed-dicom)
  [ "$name" = fuzz_vdb ] && extra+=(tests/data/malformed-vdb)
  limit=(-max_total_time="$seconds")
  # The first folder collects new inputs; the others are read-only seeds.
  echo "== $name for ${seconds}s"
  if ! "$exe" "${limit[@]}" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$build/fuzz-artifacts/$name-" "$corpus" "${extra[@]}" tests/data/malformed \
        > "$build/fuzz-artifacts/$name.log" 2>&1; then
    echo "run-fuzzers: $name FAILED; see $build/fuzz-artifacts/$name.log" >&2
    tail -40 "$build/fuzz-artifacts/$name.log" >&2
    failed+=("$name")
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-artifacts/$name.log" | tr '\n' ' '
    echo
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzzers: failures: ${failed[*]}" >&2
  exit 1
fi
echo "run-fuzzers: ${#fuzzers[@]} fuzzers ran ${seconds}s each without a finding"
