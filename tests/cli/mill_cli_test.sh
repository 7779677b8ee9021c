#!/usr/bin/env bash
# End-to-end checks of `voxray mill`: the example scene (scenes/mill-pocket-boss.toml) simulates
# from a fresh clone with every output written and the report checked in headless Chromium; the
# flag form; a plunge into the part exits 3 naming the gouge's line in the JSON; bad scenes and
# bad programs exit 1 with file:line messages and write nothing. The report's screenshot is left
# in the working folder (mill-report-screenshot.png).
#   tests/cli/mill_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
source_dir=$2
shot_dir=$PWD
source "$(dirname "$0")/check_lib.sh"
cd "$work"

check "the example scene passes with every file written" bash -c "
  '$voxray' mill '$source_dir/scenes/mill-pocket-boss.toml' -o example 2> err.txt &&
  grep -q PASS err.txt &&
  for f in stock.nrrd residue.nrrd thickness.nrrd labels.nrrd part-thickness.ply report.json report.html part.png residue.png; do
    test -s example/\$f || { echo missing \$f; exit 1; }; done"
check "the example's report.json: corner residue, scallops, no gouge" python3 -c "
import json
j = json.load(open('example/report.json'))
assert j['verdict'] == 'pass', j['verdict']
assert j['gouges']['regions'] == 0, j['gouges']
assert abs(j['residue']['max_thickness_mm'] - 6.0) < 0.05, j['residue']
zones = j['zone_area_mm2']
assert zones['excess 2'] > 10 and zones['on size'] > 5000, zones
assert j['simulation']['moves_done'] == j['program']['moves'] > 300, j['simulation']
"
check "colour_by = tool: the faces by the tool that made them (T2 the floor, T3 the walls, the top uncut)" bash -c "
  '$voxray' mill '$source_dir/scenes/mill-pocket-boss.toml' --set 'mill.colour_by=\"tool\"' --no-renders -q -o by-tool &&
  python3 -c \"
import json
a = json.load(open('by-tool/report.json'))['surface_by_tool_mm2']
assert set(a) == {'T2', 'T3', 'uncut'}, a
assert a['T3'] > a['T2'] > 100 and a['uncut'] > a['T3'], a
\""
check "--render path draws the mill report's renders with the path tracer" bash -c "
  '$voxray' mill '$source_dir/scenes/mill-pocket-boss.toml' --render path --spp 2 -q -o by-path &&
  test -s by-path/part.png && test -s by-path/residue.png && ! cmp -s by-path/part.png example/part.png"
check "the mill report opens in Chromium with every image" bash "$source_dir/scripts/check-report-in-browser.sh" example/report.html "$shot_dir/mill-report-screenshot.png"

# The part is a whole 20 x 20 x 10 block (an STL): the slot the program cuts is a gouge, and the
# ramp of line 6 deepens it to 4 mm below the top -- 3 mm from the nearest material left (the
# slot's walls), which is the gouge's depth.
cat > tools.toml <<'TOML'
[[tool]]
number = 1
type = "flat"
diameter = 6
flute_length = 8
shank_length = 20
TOML
printf 'G21 G90\nT1 M6\nG0 X7 Y10 Z2\nG1 Z-3 F200\nG1 X13\nG1 X10 Z-4\nG0 Z5\nM30\n' > plunge.nc
python3 - <<'PY'
import struct
def box(lo, hi, inward=False):  # 12 triangles, counter-clockwise from outside
    x0, y0, z0 = lo; x1, y1, z1 = hi
    v = [(x0,y0,z0),(x1,y0,z0),(x1,y1,z0),(x0,y1,z0),(x0,y0,z1),(x1,y0,z1),(x1,y1,z1),(x0,y1,z1)]
    f = [(0,2,1),(0,3,2),(4,5,6),(4,6,7),(0,1,5),(0,5,4),(1,2,6),(1,6,5),(2,3,7),(2,7,6),(3,0,4),(3,4,7)]
    return [(v[a], v[c], v[b]) if inward else (v[a], v[b], v[c]) for a, b, c in f]
tris = box((0, 0, -10), (20, 20, 0))
with open("block.stl", "wb") as out:
    out.write(b"\0" * 80 + struct.pack("<I", len(tris)))
    for t in tris:
        out.write(struct.pack("<3f", 0, 0, 0))
        for p in t: out.write(struct.pack("<3f", *p))
        out.write(b"\0\0")
PY
check "the flag form: a program that cuts into the part exits 3 with the gouge's depth and lines" bash -c "
  '$voxray' mill --gcode plunge.nc --part block.stl --tools tools.toml --stock box:0,0,-10,20,20,0 --voxel 0.2 \\
    --no-renders --json -q -o flags > flags.json; test \$? -eq 3 &&
  python3 -c \"
import json
j = json.load(open('flags.json'))
assert j['verdict'] == 'fail' and j['gouges']['regions'] >= 1, j['gouges']
assert abs(j['gouges']['max_depth_mm'] - 3.0) < 0.1 + 0.01, j['gouges']  # half a 0.2 mm voxel
lines = sorted({l for r in j['regions'] if r['type'] == 'gouge' for l in r['gcode_lines']})
assert 6 in lines, lines
\" && test -s flags/report.html && test -s flags/part-mesh-thickness.ply"

printf '[mill]\ngcode = "plunge.nc"\npart = "blok"\n[mill.stock]\nbox = { min = [0, 0, -10], max = [20, 20, 0] }\n[[mesh]]\nname = "block"\nfile = "block.stl"\n' > bad-part.toml
check "an unknown part name cites file:line:col with a suggestion and writes nothing" bash -c "
  ! '$voxray' mill bad-part.toml -o bad1 2> err.txt && grep -q \"bad-part.toml:3:8: .*did you mean 'block'\" err.txt && test ! -e bad1"
printf 'G21 G90\nT1 M6\nG0 X7 Y10 Z2\nG1 Z-3 F200\nG5 X13\nM30\n' > bad.nc
check "a bad G-code line cites file:line:col and writes nothing" bash -c "
  ! '$voxray' mill --gcode bad.nc --part block.stl --tools tools.toml --stock box:0,0,-10,20,20,0 -o bad2 2> err.txt &&
  grep -q 'bad.nc:5:' err.txt && test ! -e bad2"
check "render refuses a mill scene with a hint" bash -c "
  ! '$voxray' render '$source_dir/scenes/mill-pocket-boss.toml' -o x.png 2> err.txt && grep -q 'voxray mill SCENE' err.txt"

finish_checks "mill_cli"
