#!/usr/bin/env bash
# End-to-end checks of OpenVDB files through the CLI: `voxray voxelize --mode sdf -o x.vdb`
# writes a level set and `--mode antialiased` a fog volume, `voxray info` describes them (format,
# grid, class), `voxray render x.vdb` draws one with the automatic scene, `--save-volume` writes
# the classified extinction that reads back, a scene picks the grid by name (volume.grid), and a
# missing grid name or a broken file exits 1 with a message naming the file.
#   tests/cli/vdb_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
source "$(dirname "$0")/check_lib.sh"
cd "$work"

# box.toml: a CSG box 12 x 8 x 6 mm (voxray voxelize takes a scene's [[csg]] solid).
cat > box.toml <<'TOML'
[[csg]]
name = "box"
tree = { primitive = "box", min = [0, 0, 0], max = [12, 8, 6] }
TOML

check "voxelize --mode sdf -o box.vdb" "$voxray" voxelize box.toml -o box.vdb --spacing 0.5 --mode sdf -q
check "voxelize --mode antialiased -o fog.vdb" "$voxray" voxelize box.toml -o fog.vdb --spacing 0.5 --mode antialiased -q
check "box.vdb starts with the OpenVDB magic" bash -c "head -c 4 box.vdb | od -An -c | grep -q 'B   D   V'"
check "info box.vdb: OpenVDB level set" bash -c "'$voxray' info box.vdb > info.txt && grep -q 'OpenVDB' info.txt && grep -q 'level set' info.txt"
check "info --json fog.vdb: fog volume named density" bash -c "'$voxray' info fog.vdb --json > info.json && python3 -c \"
import json; j = json.load(open('info.json'))
assert j['format'] == 'OpenVDB', j['format']
s = json.dumps(j); assert 'fog volume' in s and 'density' in s, s
\""
# The SDF's interior: the box centre (6, 4, 3) is 3 mm from the nearest face, clamped to the
# band (4 voxels = 2 mm) in the file: the minimum is -2.
check "info box.vdb: values span -band .. +band in mm" bash -c "'$voxray' info box.vdb --json | python3 -c \"
import json, sys; j = json.load(sys.stdin)
assert j['min'] == -2.0 and j['max'] == 2.0, (j['min'], j['max'])
assert j['value_unit'] == 'mm', j.get('value_unit')
assert j['metadata']['vdb_grid_class'] == 'level set', j['metadata']
\""
check "render box.vdb -o box.png" "$voxray" render box.vdb -o box.png --width 64 --height 48 --spp 1 -q
check "box.png exists" test -s box.png
check "render fog.vdb --save-volume sigma.vdb" "$voxray" render fog.vdb -o fog.png --width 32 --height 24 --spp 1 -q --save-volume sigma.vdb
check "sigma.vdb reads back" bash -c "'$voxray' info sigma.vdb > sigma.txt && grep -q 'OpenVDB' sigma.txt && grep -q '1/mm' sigma.txt"
check "info --grid missing: exit 1 listing the grids" bash -c "! '$voxray' info box.vdb --grid flame 2> err.txt && grep -q \"no grid named 'flame'\" err.txt && grep -q \"'surface'\" err.txt"
# A scene naming the grid (volume.grid), and a wrong name: exit 1 naming the grids there are.
cat > scene.toml <<'TOML'
[film]
width = 32
height = 24
spp = 1
[camera]
position = [6, -40, 3]
look_at = [6, 4, 3]
[[volume]]
file = "box.vdb"
grid = "surface"
[volume.opacity]
points = [ { value = -2, alpha = 1 }, { value = 0, alpha = 1 }, { value = 0.01, alpha = 0 }, { value = 2, alpha = 0 } ]
TOML
check "render a scene with grid = \"surface\"" "$voxray" render scene.toml -o scene.png -q
check "render --set volume.grid=flame: exit 1 listing the grids" bash -c "! '$voxray' render scene.toml -o bad.png -q --set volume.grid=flame 2> err.txt && grep -q \"no grid named 'flame'\" err.txt && grep -q \"'surface'\" err.txt"
check "render box.vdb --grid surface" "$voxray" render box.vdb --grid surface -o grid.png --width 16 --height 12 --spp 1 -q
head -c 100 box.vdb > cut.vdb
check "a truncated file: exit 1 naming it" bash -c "! '$voxray' info cut.vdb 2> err.txt && grep -q 'cut.vdb' err.txt"
finish_checks vdb_cli
