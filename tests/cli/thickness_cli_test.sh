#!/usr/bin/env bash
# End-to-end checks of `voxray thickness` on generated solids: a 2 mm plate (STL) passes a
# 1.5 mm minimum wall with every report file written and the page checked in headless Chromium,
# and fails 2.5 mm with exit code 3 and its regions; a CT of a 3 mm spherical shell (f32 NRRD
# of its signed field) reads 3 mm on its sub-voxel iso-surface, also through --json; a phantom
# ball with --iso auto reads its diameter; bad input exits 1 with a message. The report's
# screenshot is left in the working folder (thickness-report-screenshot.png).
#   tests/cli/thickness_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
source_dir=$2
shot_dir=$PWD
source "$(dirname "$0")/check_lib.sh"
cd "$work"

python3 - <<'PY'
import math, struct
# plate.stl: the box 20 x 10 x 2 mm, outward; open.stl: the same without one triangle.
lo, hi = (0.0, 0.0, 0.0), (20.0, 10.0, 2.0)
corner = lambda i: tuple(hi[a] if i >> a & 1 else lo[a] for a in range(3))
quads = [(0, 2, 6, 4), (1, 3, 7, 5), (0, 1, 5, 4), (2, 3, 7, 6), (0, 1, 3, 2), (4, 5, 7, 6)]
centre = tuple(0.5 * (lo[a] + hi[a]) for a in range(3))
tris = []
for q in quads:
    for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
        a, b, c = (corner(i) for i in t)
        n = [(b[1]-a[1])*(c[2]-a[2]) - (b[2]-a[2])*(c[1]-a[1]), (b[2]-a[2])*(c[0]-a[0]) - (b[0]-a[0])*(c[2]-a[2]),
             (b[0]-a[0])*(c[1]-a[1]) - (b[1]-a[1])*(c[0]-a[0])]
        m = [(a[k] + b[k] + c[k]) / 3 - centre[k] for k in range(3)]
        if sum(n[k] * m[k] for k in range(3)) < 0:
            b, c = c, b
        tris.append((a, b, c))
def stl(name, tris):
    with open(name, "w") as f:
        f.write("solid plate\n")
        for a, b, c in tris:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for v in (a, b, c):
                f.write("   vertex %g %g %g\n" % v)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid plate\n")
stl("plate.stl", tris)
stl("open.stl", tris[:-1])
# shell.nrrd: min(r - 6, 9 - r) mm on a 44^3 grid of 0.5 mm, f32, centre off the lattice.
n, h, o = 44, 0.5, -10.75
c = (0.13, -0.21, 0.07)
vals = []
for k in range(n):
    for j in range(n):
        for i in range(n):
            p = (o + h * i - c[0], o + h * j - c[1], o + h * k - c[2])
            r = math.sqrt(p[0] ** 2 + p[1] ** 2 + p[2] ** 2)
            vals.append(min(r - 6.0, 9.0 - r))
with open("shell.nrrd", "wb") as f:
    f.write(b"NRRD0004\ntype: float\ndimension: 3\nsizes: 44 44 44\nspace: left-posterior-superior\n"
            b"space directions: (0.5,0,0) (0,0.5,0) (0,0,0.5)\nspace origin: (-10.75,-10.75,-10.75)\n"
            b"endian: little\nencoding: raw\n\n")
    f.write(struct.pack("<%df" % len(vals), *vals))
PY
"$voxray" make-phantom sphere --dims 48 --type u16 --radius 18 --blur 1 --material 1000 -q -o ball.nrrd

check "a 2 mm plate passes a 1.5 mm minimum wall, every file written" bash -c "
  '$voxray' thickness plate.stl --min-wall 1.5 -o plate 2> err.txt && grep -q PASS err.txt &&
  for f in report.html report.json thickness.csv regions.csv thickness.ply thickness_front.png thickness_side.png \
           thickness_top.png thickness_oblique.png; do test -s plate/\$f || { echo missing \$f; exit 1; }; done"
check "report.json carries the figures" python3 -c "
import json
j = json.load(open('plate/report.json'))
assert j['verdict'] == 'pass' and j['kind'] == 'mesh' and j['method'] == 'ray', (j['verdict'], j['method'])
s = j['sphere']
assert abs(s['percentiles_mm']['p50'] - 2) < 1e-3 and abs(s['minimum_mm'] - 2) < 1e-3, s
assert abs(j['ray']['percentiles_mm']['p5'] - 2) < 1e-3, j['ray']
assert j['thin_regions'] == [] and j['min_wall_mm'] == 1.5
"
check "thickness.csv is bounded and carries both methods" bash -c "
  '$voxray' thickness plate.stl --csv-rows 500 -q -o small && python3 -c \"
import csv
rows = list(csv.DictReader(open('small/thickness.csv')))
assert 0 < len(rows) <= 500, len(rows)
assert abs(float(rows[0]['sphere_mm']) - 2) < 1e-3 or float(rows[0]['ray_mm']) > 9, rows[0]
\""
check "thickness.ply has the scalars" bash -c "
  head -c 600 plate/thickness.ply | grep -q 'property float thickness' &&
  head -c 600 plate/thickness.ply | grep -q 'property float ray_thickness' &&
  head -c 600 plate/thickness.ply | grep -q 'property float sphere_thickness'"
check "the report opens in Chromium with every image" bash "$source_dir/scripts/check-report-in-browser.sh" plate/report.html "$shot_dir/thickness-report-screenshot.png"
check "a 2.5 mm minimum wall fails with exit 3 and lists the region" bash -c "
  '$voxray' thickness plate.stl --min-wall 2.5 -o thin 2> err.txt; test \$? -eq 3 && grep -q FAIL err.txt &&
  test -s thin/report.html && python3 -c \"
import json, csv
j = json.load(open('thin/report.json'))
assert j['verdict'] == 'fail' and len(j['thin_regions']) >= 1, j['thin_regions']
assert abs(j['thin_regions'][0]['min_mm'] - 2) < 1e-3, j['thin_regions'][0]
assert len(list(csv.DictReader(open('thin/regions.csv')))) == len(j['thin_regions'])
\""
check "a CT shell reads 3 mm on its sub-voxel iso-surface (--json)" bash -c "
  '$voxray' thickness shell.nrrd --iso 0 --min-wall 2.9 --json -q -o shell > out.json && python3 -c \"
import json
j = json.load(open('out.json'))
assert j['kind'] == 'volume' and j['verdict'] == 'pass', j['verdict']
for m in ('ray', 'sphere'):
    s = j[m]
    assert abs(s['percentiles_mm']['p1'] - 3) < 0.05 and abs(s['percentiles_mm']['p99'] - 3) < 0.05, s
    assert abs(s['minimum_mm'] - 3) < 0.05, s
\""
check "--iso auto on a phantom ball reads its diameter" bash -c "
  '$voxray' thickness ball.nrrd --method ray --json -q -o ball | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert \"ISO-50\" in j[\"iso\"][\"how\"], j[\"iso\"]
assert abs(j[\"ray\"][\"percentiles_mm\"][\"p50\"] - 36) < 0.3, j[\"ray\"]
'"
check "--one-method measures only the chosen method" bash -c "
  '$voxray' thickness plate.stl --method sphere --one-method --min-wall 1.5 --json -q -o one | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j[\"both_methods\"] is False and j[\"verdict\"] == \"pass\", j[\"verdict\"]
assert j[\"ray\"][\"minimum_mm\"] is None and abs(j[\"sphere\"][\"minimum_mm\"] - 2) < 1e-3, (j[\"ray\"], j[\"sphere\"])
'"
check "an open mesh exits 1 and says it is not closed" bash -c "
  '$voxray' thickness open.stl -o x 2> err.txt; test \$? -eq 1 && grep -q 'not a closed surface' err.txt"
check "a missing file exits 1 with its name" bash -c "
  '$voxray' thickness nothere.stl -o x 2> err.txt; test \$? -eq 1 && grep -q nothere.stl err.txt"
check "a bad --method exits 1" bash -c "
  '$voxray' thickness plate.stl --method banana -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--method' err.txt"
check "a negative --min-wall exits 1" bash -c "
  '$voxray' thickness plate.stl --min-wall -1 -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--min-wall' err.txt"
check "a zero --min-wall exits 1" bash -c "
  '$voxray' thickness plate.stl --min-wall 0 -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--min-wall' err.txt"
check "--iso on a mesh exits 1" bash -c "
  '$voxray' thickness plate.stl --iso 3 -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--iso' err.txt"
check "an iso outside the values says so" bash -c "
  '$voxray' thickness shell.nrrd --iso 50 -o x 2> err.txt; test \$? -eq 1 && grep -q 'no iso-surface' err.txt"

finish_checks "thickness_cli"
