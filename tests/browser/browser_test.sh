#!/usr/bin/env bash
# One browser test: write a sample report variant, run the checker on it, and judge the
# checker's verdict. A broken variant passes only if the checker fails for the expected reason,
# so a missing browser (or any other failure) can never make it pass.
#   tests/browser/browser_test.sh WRITER CHECKER OUTDIR VARIANT [EXPECTED_FAILURE_REGEX]
set -uo pipefail
writer=$1 checker=$2 outdir=$3 variant=$4 expected=${5:-}
mkdir -p "$outdir"
report="$outdir/$variant.html" screenshot="$outdir/$variant.png"

"$writer" "$report" "$variant" || { echo "FAIL: the sample report '$variant' was not written"; exit 1; }
output=$(bash "$checker" "$report" "$screenshot" 2>&1)
rc=$?
echo "$output"

if [ -z "$expected" ]; then
  [ $rc -eq 0 ] || { echo "FAIL: the checker rejected the good report"; exit 1; }
  echo "screenshot: $screenshot"
  exit 0
fi
if [ $rc -eq 0 ]; then
  echo "FAIL: the checker passed '$variant', which is broken on purpose"
  exit 1
fi
if ! grep -Eq -- "$expected" <<<"$output"; then
  echo "FAIL: the checker failed '$variant' but not for the expected reason (/$expected/)"
  exit 1
fi
echo "ok: '$variant' was rejected as expected"
