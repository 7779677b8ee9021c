#!/usr/bin/env bash
# End-to-end checks of `voxray compare` on a generated pair: a sphere phantom, its own iso-surface
# (voxray mesh) passes with every report file written and the page checked in headless Chromium;
# the same mesh scaled by 1.05 fails with exit code 3; --iso auto says which peaks it took; an
# inch-sized mesh gets the --mesh-units hint; bad input exits 1 with a message. Issue 15: a
# signed distance (material below the iso value) is detected; a lopsided block turned 90 degrees,
# shifted and written in metres is found by --align global and its transform saved and reused;
# scaled ICP alone says it found no fit; samples.csv.gz only on request. The report's screenshot
# is left in the working folder (compare-report-screenshot.png).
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
  for f in report.html report.json deviation.ply deviation_front.png deviation_side.png deviation_top.png hybrid.png; do
    test -s same/\$f || { echo missing \$f; exit 1; }; done && test ! -e same/samples.csv.gz"
# An iso value within 15 % of the range's low end: the hybrid view's opacity ramp would start
# below the range, which the report's scene text once wrote as two equal points (exit 1).
"$voxray" mesh sphere.nrrd --iso 100 -q -o low.stl
check "an iso value near the range's end still gets the hybrid view" bash -c "
  '$voxray' compare sphere.nrrd low.stl --iso 100 -q -o low; rc=\$?; test \$rc -eq 0 -o \$rc -eq 3 && test -s low/hybrid.png"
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
"$voxray" compare sphere.nrrd sphere.stl --iso 500 --tolerance 0.05 --samples-csv -q -o with-csv
check "--samples-csv writes samples.csv.gz, a row per sample" python3 -c "
import csv, gzip, io, json
j = json.load(open('with-csv/report.json'))
rows = list(csv.DictReader(io.TextIOWrapper(gzip.open('with-csv/samples.csv.gz'))))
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

# Issue 15: polarity and an unknown pose. A 24 x 16 x 10 mm block with one corner pulled out (no
# symmetry), its signed distance (negative inside), and the block turned 90 degrees about z,
# shifted 10 mm and written in metres.
python3 - <<'PY'
import math, struct
lo, hi = (100.0, -50.0, 30.0), (124.0, -34.0, 40.0)
corner = lambda i: [hi[a] if i >> a & 1 else lo[a] for a in range(3)]
pts = [corner(i) for i in range(8)]
pts[7] = [pts[7][0] + 3, pts[7][1] + 2, pts[7][2] + 2]
quads = [(0, 2, 6, 4), (1, 3, 7, 5), (0, 1, 5, 4), (2, 3, 7, 6), (0, 1, 3, 2), (4, 5, 7, 6)]
centre = [0.5 * (lo[a] + hi[a]) for a in range(3)]
tris = []
for q in quads:
    for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
        a, b, c = (pts[i] for i in t)
        n = [(b[1]-a[1])*(c[2]-a[2]) - (b[2]-a[2])*(c[1]-a[1]), (b[2]-a[2])*(c[0]-a[0]) - (b[0]-a[0])*(c[2]-a[2]),
             (b[0]-a[0])*(c[1]-a[1]) - (b[1]-a[1])*(c[0]-a[0])]
        m = [(a[k] + b[k] + c[k]) / 3 - centre[k] for k in range(3)]
        tris.append((a, c, b) if sum(n[k] * m[k] for k in range(3)) < 0 else (a, b, c))
def write(name, f):
    out = bytearray(80) + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)
        for p in t: out += struct.pack("<3f", *f(p))
        out += b"\0\0"
    open(name, "wb").write(out)
write("block.stl", lambda p: p)
def turned(p):
    x, y, z = p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]
    return [(-y + centre[0] + 10) / 1000, (x + centre[1]) / 1000, (z + centre[2]) / 1000]
write("block-turned-m.stl", turned)
PY
"$voxray" voxelize block.stl --spacing 0.5 --mode sdf --padding 6 -q -o block-sdf.nrrd

check "a signed distance is detected as material below and passes" bash -c "
  '$voxray' compare block-sdf.nrrd block.stl --iso 0 --json -q -o sdf > sdf.json && python3 -c '
import json
j = json.load(open(\"sdf.json\"))
assert j[\"verdict\"] == \"pass\", j[\"verdict\"]
assert j[\"material\"][\"side\"] == \"below\" and j[\"material\"][\"detected\"], j[\"material\"]
assert j[\"overlap\"][\"dice\"] > 0.98, j[\"overlap\"]
assert any(\"below the iso value\" in n for n in j[\"notes\"]), j[\"notes\"]
'"
check "--material above on a signed distance is measured as asked, with a note" bash -c "
  '$voxray' compare block-sdf.nrrd block.stl --iso 0 --material above -o sdf-above 2> err.txt
  grep -q 'says material below' err.txt"
check "an unknown pose in metres: --align global finds it and saves the transform" bash -c "
  '$voxray' compare block-sdf.nrrd block-turned-m.stl --iso 0 --mesh-units m --align global --icp-scale \
    --save-transform found.tfm --json -q -o global > global.json && python3 -c '
import json
j = json.load(open(\"global.json\"))
reg = j[\"alignment\"][\"registration\"]
assert j[\"verdict\"] == \"pass\" and reg[\"ok\"], (j[\"verdict\"], reg)
assert abs(reg[\"scale\"] - 1) < 1e-3 and reg[\"matched_fraction\"] > 0.99, reg
' && head -1 found.tfm | grep -q 'Insight Transform File'"
check "--initial-transform takes the saved alignment back" bash -c "
  '$voxray' compare block-sdf.nrrd block-turned-m.stl --iso 0 --mesh-units m --initial-transform found.tfm -q -o reused"
check "scaled ICP from 90 degrees does not collapse: it says it found no fit" bash -c "
  '$voxray' compare block-sdf.nrrd block-turned-m.stl --iso 0 --mesh-units m --align icp --icp-scale -o icp-only 2> err.txt
  test \$? -eq 3 && grep -q 'registration failed' err.txt && grep -q 'try --align global' err.txt"
check "a malformed transform file exits 1 with file:line:col" bash -c "
  printf '1 0 0 0\\n0 1 0 0\\n0 0 one 0\\n' > bad.txt
  '$voxray' compare block-sdf.nrrd block.stl --initial-transform bad.txt -o x 2> err.txt; test \$? -eq 1 &&
  grep -q 'bad.txt:3:5: expected a finite number' err.txt"

finish_checks "compare_cli"
