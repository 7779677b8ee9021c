#!/usr/bin/env bash
# End-to-end checks of `voxray porosity` on a part the test writes itself (a small NRRD of a
# material block with three spherical pores of known radii and centres, one pore cut by the
# outer surface and one dense inclusion, from the analytic signed distance): the counts, volumes
# and centroids in report.json, pores.csv, the report in headless Chromium, the verdict's exit
# codes, --json, --iso auto, --quiet, and clear errors for bad input. The report's screenshot is
# left in the working folder (porosity-report-screenshot.png).
#   tests/cli/porosity_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
source_dir=$2
shot_dir=$PWD
source "$(dirname "$0")/check_lib.sh"
cd "$work"

python3 - <<'PY'
import math, struct, json
n, h = 48, 0.5
lo, hi = 5.3, 42.6
pores = [((16.3, 17.2, 18.1), 5.0), ((31.4, 30.6, 29.2), 4.0), ((17.7, 31.2, 30.4), 3.0)]
cut = ((42.6, 20.3, 32.2), 3.0)
incl = ((31.2, 16.4, 32.5), 3.5)
ramp = lambda s: min(1.0, max(0.0, 0.5 + s / 4.0))
def box_sd(x):
    inner = min(min(c - lo, hi - c) for c in x)
    if inner >= 0: return inner
    return -math.sqrt(sum(max(0.0, lo - c, c - hi) ** 2 for c in x))
vals = []
for k in range(n):
    for j in range(n):
        for i in range(n):
            x = (i, j, k)
            sd = box_sd(x)
            for c, r in pores + [cut]:
                sd = min(sd, math.dist(x, c) - r)
            v = 1000.0 * ramp(sd) + 1000.0 * ramp(incl[1] - math.dist(x, incl[0]))
            vals.append(v)
def nrrd(name, values):
    with open(name, "wb") as f:
        f.write(("NRRD0004\ntype: float\ndimension: 3\nspace: left-posterior-superior\nsizes: %d %d %d\n"
                 "space directions: (%g,0,0) (0,%g,0) (0,0,%g)\nspace origin: (10,-5,2)\nencoding: raw\nendian: little\n\n"
                 % (n, n, n, h, h, h)).encode())
        f.write(struct.pack("<%df" % len(values), *values))
nrrd("part.nrrd", vals)
nrrd("flat.nrrd", [700.0] * len(vals))
truth = {"h": h, "origin": [10, -5, 2], "pores": [{"centre": c, "r": r} for c, r in pores], "inclusion": {"centre": incl[0], "r": incl[1]},
         "part_volume_mm3": ((hi - lo) ** 3 - 0.5 * 4 / 3 * math.pi * cut[1] ** 3) * h ** 3}
json.dump(truth, open("truth.json", "w"))
PY

check "a part with pores and an inclusion: every file written" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --inclusion-threshold 1500 -o rep 2> err.txt &&
  grep -q '3 pore(s)' err.txt && grep -q '1 inclusion(s)' err.txt &&
  for f in report.html report.json pores.csv pore_size.nrrd render.png; do
    test -s rep/\$f || { echo missing \$f; exit 1; }; done &&
  ! ls rep | grep -q tmp"
check "report.json: counts, volumes within 2 %, centroids within 0.1 voxel, porosity" python3 -c "
import json, math
j = json.load(open('rep/report.json'))
t = json.load(open('truth.json'))
h = t['h']
assert j['pore_count'] == 3, j['pore_count']
assert j['verdict'] == 'none'
assert j['connectivity'] == 6 and j['reconstruction'] == 'catmull-rom'
assert abs(j['min_voxels'] - 8) < 1e-9
total = 0
for tp in t['pores']:
    c = [t['origin'][a] + h * tp['centre'][a] for a in range(3)]
    p = min(j['pores'], key=lambda p: math.dist(p['centroid_mm'], c))
    v = 4 / 3 * math.pi * (tp['r'] * h) ** 3
    total += v
    assert abs(p['volume_mm3'] / v - 1) < 0.02, (tp, p['volume_mm3'], v)
    assert math.dist(p['centroid_mm'], c) < 0.1 * h, (tp, p['centroid_mm'], c)
    assert abs(p['equivalent_diameter_mm'] - 2 * tp['r'] * h) < 0.02 * tp['r'] * h
    assert 0.95 < p['sphericity'] < 1.05, p['sphericity']
assert abs(j['part_volume_mm3'] / t['part_volume_mm3'] - 1) < 0.002, (j['part_volume_mm3'], t['part_volume_mm3'])
assert abs(j['porosity'] / (total / t['part_volume_mm3']) - 1) < 0.01, j['porosity']
assert j['inclusion_count'] == 1
i = j['inclusions'][0]
c = [t['origin'][a] + h * t['inclusion']['centre'][a] for a in range(3)]
assert math.dist(i['centroid_mm'], c) < 0.1 * h, i
assert abs(i['volume_mm3'] / (4 / 3 * math.pi * (t['inclusion']['r'] * h) ** 3) - 1) < 0.02, i
"
check "pores.csv has a row per pore and inclusion" python3 -c "
import csv, json
j = json.load(open('rep/report.json'))
rows = list(csv.DictReader(open('rep/pores.csv')))
assert len(rows) == j['pore_count'] + j['inclusion_count'], len(rows)
assert [r['kind'] for r in rows] == ['pore'] * 3 + ['inclusion']
assert abs(float(rows[0]['volume_mm3']) - j['pores'][0]['volume_mm3']) < 1e-9
"
check "the report opens in Chromium with every image" bash "$source_dir/scripts/check-report-in-browser.sh" rep/report.html "$shot_dir/porosity-report-screenshot.png"
check "the report has the histogram, the table and the render" bash -c "
  grep -q 'Pore sizes' rep/report.html && grep -q 'Largest pores' rep/report.html && grep -q 'Largest inclusions' rep/report.html &&
  grep -q 'data:image/png;base64' rep/report.html && grep -q '<svg' rep/report.html"
check "--max-porosity over the limit fails with exit 3" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --max-porosity 0.001 --no-render -o fail 2> err.txt; test \$? -eq 3 &&
  grep -q FAIL err.txt && test -s fail/report.html && python3 -c \"import json; assert json.load(open('fail/report.json'))['verdict'] == 'fail'\""
check "--max-porosity under the limit passes" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --max-porosity 0.05 --no-render -o pass 2> err.txt && grep -q PASS err.txt"
check "--json prints report.json's figures, --iso auto finds the ISO-50 threshold" bash -c "
  '$voxray' porosity part.nrrd --json --no-render -o auto > out.json &&
  python3 -c \"
import json
j = json.load(open('out.json'))
assert abs(j['iso']['value'] - 500) < 50 and 'ISO-50' in j['iso']['how'], j['iso']
assert j['pore_count'] == 3, j['pore_count']
assert json.load(open('auto/report.json'))['porosity'] == j['porosity']
\""
check "--min-voxels and --min-volume set the minimum size" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --min-voxels 200 --no-render --json -q -o big | python3 -c \"
import json, sys
j = json.load(sys.stdin)
assert j['pore_count'] == 2 and j['small_voids']['count'] == 1, j
\" &&
  '$voxray' porosity part.nrrd --iso 500 --min-volume 100 --no-render --json -q -o none | python3 -c \"
import json, sys
j = json.load(sys.stdin)
assert j['pore_count'] == 0 and j['porosity'] == 0, j
\""
check "--quiet prints nothing" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --no-render -q -o quiet > out.txt 2> err.txt && ! test -s out.txt && ! test -s err.txt"
check "--reconstruction trilinear measures the pores smaller" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --reconstruction trilinear --no-render --json -q -o tri > tri.json &&
  python3 -c \"
import json
a = json.load(open('tri.json')); b = json.load(open('rep/report.json'))
assert a['reconstruction'] == 'trilinear' and a['pore_volume_mm3'] < 0.99 * b['pore_volume_mm3'], (a['pore_volume_mm3'], b['pore_volume_mm3'])
\""
check "a bad --iso exits 1" bash -c "
  '$voxray' porosity part.nrrd --iso banana -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--iso' err.txt"
check "--min-volume with --min-voxels exits 1" bash -c "
  '$voxray' porosity part.nrrd --min-volume 1 --min-voxels 8 -o x 2> err.txt; test \$? -eq 1 && grep -q 'one of them' err.txt"
check "--max-porosity beyond [0, 1] exits 1" bash -c "
  '$voxray' porosity part.nrrd --max-porosity 2 -o x 2> err.txt; test \$? -eq 1 && grep -q -- '--max-porosity' err.txt"
check "--reconstruction takes two names" bash -c "
  '$voxray' porosity part.nrrd --reconstruction nearest -o x 2> err.txt; test \$? -eq 1 && grep -q 'catmull-rom' err.txt"
check "an inclusion threshold under the iso value exits 1" bash -c "
  '$voxray' porosity part.nrrd --iso 500 --inclusion-threshold 100 -o x 2> err.txt; test \$? -eq 1 && grep -q 'above the iso' err.txt"
check "a constant volume exits 1 and says so" bash -c "
  '$voxray' porosity flat.nrrd --iso 500 -o x 2> err.txt; test \$? -eq 1 && grep -q constant err.txt"
check "an iso outside the values exits 1" bash -c "
  '$voxray' porosity part.nrrd --iso 5000 -o x 2> err.txt; test \$? -eq 1 && grep -q 'outside the volume' err.txt"
check "a missing volume exits 1 with its name" bash -c "
  '$voxray' porosity nothere.nrrd -o x 2> err.txt; test \$? -eq 1 && grep -q nothere.nrrd err.txt"

finish_checks "porosity_cli"
