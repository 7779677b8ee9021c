#!/usr/bin/env bash
# End-to-end checks of `voxray compare` on a generated pair: a sphere phantom, its own iso-surface
# (voxray mesh) passes with every report file written and the page checked in headless Chromium;
# the same mesh scaled by 1.05 fails with exit code 3; --iso auto says which peaks it took; an
# inch-sized mesh gets the --mesh-units hint; bad input exits 1 with a message. The report's
# screenshot is left in the working folder (compare-report-screenshot.png).
#   tests/cli/compare_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
source_dir=$2
shot_dir=$PWD  # the report's screenshot stays here (ctest: the build's tests folder)
source "$(dirname "$0")/check_lib.sh"
cd "$work"

"$voxray" make-phantom sphere --dims 48 --type u16 --radius 18 --blur 1 --material 1000 -q -o sphere.nrrd
"$voxray" mesh sphere.nrrd --iso 500 -q -o sphere.stl
python3 - <<'PY'
import struct
# sphere.stl scaled by 1.05 about the origin (the phantom's centre), and by 1/25.4 (inches).
data = open("sphere.stl", "rb").read()
n = struct.unpack_from("<I", data, 80)[0]
for name, f in (("bigger.stl", 1.05), ("inches.stl", 1 / 25.4)):
    out = bytearray(data[:84])
    for i in range(n):
        rec = list(struct.unpack_from("<12fH", data, 84 + 50 * i))
        for k in range(3, 12):
            rec[k] *= f
        out += struct.pack("<12fH", *rec)
    open(name, "wb").write(out)
PY

check "own iso-surface passes, every file written" bash -c "
  '$voxray' compare sphere.nrrd sphere.stl --iso 500 --tolerance 0.05 -o same 2> err.txt &&
  grep -q PASS err.txt &&
  for f in report.html report.json samples.csv deviation.ply deviation_front.png deviation_side.png deviation_top.png hybrid.png; do
    test -s same/\$f || { echo missing \$f; exit 1; }; done"
check "report.json carries the figures" python3 -c "
import json
j = json.load(open('same/report.json'))
assert j['verdict'] == 'pass', j['verdict']
m = j['mesh_to_iso']
assert m['hausdorff_mm'] < 0.05 and abs(m['mean_mm']) < 0.01, m
assert 0 < m['relative_to_bbox_diagonal']['hausdorff'] < 1e-2, m
assert j['overlap']['dice'] > 0.99, j['overlap']
assert j['iso']['value'] == 500
"
check "samples.csv has a row per sample" python3 -c "
import csv, json
j = json.load(open('same/report.json'))
rows = list(csv.DictReader(open('same/samples.csv')))
assert len(rows) == j['mesh_to_iso']['samples'] + j['iso_to_mesh']['samples'], len(rows)
assert {r['direction'] for r in rows} == {'mesh_to_iso', 'iso_to_mesh'}
"
check "deviation.ply has the scalar" bash -c "head -c 400 same/deviation.ply | grep -q 'property float deviation'"
check "the report opens in Chromium with every image" bash "$source_dir/scripts/check-report-in-browser.sh" same/report.html "$shot_dir/compare-report-screenshot.png"
check "--render path draws the report's views with the path tracer" bash -c "
  '$voxray' compare sphere.nrrd sphere.stl --iso 500 --tolerance 0.05 --render path --spp 2 -q -o path-views &&
  test -s path-views/hybrid.png && test -s path-views/deviation_front.png &&
  ! cmp -s path-views/hybrid.png same/hybrid.png"
check "--render takes ray or path only" bash -c "
  ! '$voxray' compare sphere.nrrd sphere.stl --render cycles -o x 2> err.txt && grep -q 'cycles' err.txt"
check "a 5% larger mesh fails with exit 3" bash -c "
  '$voxray' compare sphere.nrrd bigger.stl --iso 500 --tolerance 0.1 -o bigger 2> err.txt; test \$? -eq 3 &&
  grep -q FAIL err.txt && test -s bigger/report.html"
check "iso auto names its peaks" bash -c "
  '$voxray' compare sphere.nrrd sphere.stl --json -q -o auto | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert \"ISO-50\" in j[\"iso\"][\"how\"] and abs(j[\"iso\"][\"value\"] - 500) < 25, j[\"iso\"]
'"
check "an inch-sized mesh gets the units hint" bash -c "
  '$voxray' compare sphere.nrrd inches.stl --iso 500 -o inches 2> err.txt; grep -q -- '--mesh-units in' err.txt"
check "--mesh-units in fixes it" bash -c "
  '$voxray' compare sphere.nrrd inches.stl --iso 500 --mesh-units in --tolerance 0.05 -q -o inches-fixed"
check "a missing mesh exits 1 with its name" bash -c "
  '$voxray' compare sphere.nrrd nothere.stl -o x 2> err.txt; test \$? -eq 1 && grep -q nothere.stl err.txt"
check "a bad --iso exits 1" bash -c "
  '$voxray' compare sphere.nrrd sphere.stl --iso banana -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--iso' err.txt"
check "an iso outside the values says so" bash -c "
  '$voxray' compare sphere.nrrd sphere.stl --iso 5000 -o x 2> err.txt; test \$? -eq 1 && grep -q 'no iso-surface' err.txt"

finish_checks "compare_cli"
