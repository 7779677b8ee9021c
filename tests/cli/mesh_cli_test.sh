#!/usr/bin/env bash
# End-to-end checks of `voxray mesh`: a sphere phantom meshed to STL and PLY, `voxray info` says
# the result is closed, --json carries the figures, and bad input exits non-zero with a message
# and writes nothing.
#   tests/cli/mesh_cli_test.sh VOXRAY_BINARY
set -uo pipefail
voxray=$1
source "$(dirname "$0")/check_lib.sh"
cd "$work"

"$voxray" make-phantom sphere --dims 40 --type u16 --material 1000 -q -o sphere.nrrd
check "mesh --help documents --iso" bash -c "'$voxray' mesh --help | grep -q -- '--iso'"
check "mesh writes an STL and says closed" bash -c "
  '$voxray' mesh sphere.nrrd --iso 500 -o sphere.stl 2> err.txt && test -s sphere.stl && grep -q 'closed' err.txt"
check "info reads the STL as a closed surface" bash -c "'$voxray' info sphere.stl --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j[\"closed\"] and j[\"boundary_edges\"] == 0 and j[\"non_manifold_edges\"] == 0, j
assert j[\"misoriented_edges\"] == 0 and j[\"signed_volume_mm3\"] > 0, j
'"
check "tricubic PLY with --json" bash -c "'$voxray' mesh sphere.nrrd --iso 500 -o sphere.ply --reconstruction tricubic --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j[\"closed\"] and j[\"triangles\"] > 1000 and j[\"projected_vertices\"] > 0, j
assert set(j[\"seconds\"]) >= {\"read\", \"extract\", \"project\", \"write\"}, j
' && head -c 200 sphere.ply | grep -q 'binary_little_endian'"
check "info of a PLY of version 9.9 exits 1 with where" bash -c "
  printf 'ply\\nformat ascii 9.9\\nelement vertex 0\\nend_header\\n' > v99.ply
  '$voxray' info v99.ply 2> err.txt; test \$? -eq 1 && grep -q 'v99.ply:2:14: PLY version' err.txt"
check "info of a mesh 0.15 mm across says it is probably in metres" bash -c "
  printf 'solid t\\nfacet normal 0 0 1\\nouter loop\\nvertex 0 0 0\\nvertex 0.1 0 0\\nvertex 0 0.1 0.05\\nendloop\\nendfacet\\nendsolid t\\n' > tiny.stl
  '$voxray' info tiny.stl | grep -q 'hint: .*probably in metres' && '$voxray' info tiny.stl --json | grep -q 'mesh-units m'"
check "-q prints nothing" bash -c "'$voxray' mesh sphere.nrrd --iso 500 -o q.stl -q 2> err.txt && test ! -s err.txt && test -s q.stl"
check "an iso outside the values exits 1 and writes nothing" bash -c "
  ! '$voxray' mesh sphere.nrrd --iso 99999 -o bad.stl 2> err.txt && grep -q 'outside the values' err.txt && test ! -e bad.stl"
check "a missing volume exits 1 naming it" bash -c "
  ! '$voxray' mesh missing.nrrd --iso 1 -o m.stl 2> err.txt && grep -q 'missing.nrrd' err.txt && test ! -e m.stl"
check "an unknown output type is refused" bash -c "
  ! '$voxray' mesh sphere.nrrd --iso 500 -o out.obj 2> err.txt && grep -q 'use .stl or .ply' err.txt && test ! -e out.obj"
check "an unknown reconstruction suggests one" bash -c "
  ! '$voxray' mesh sphere.nrrd --iso 500 -o r.stl --reconstruction tricubc 2> err.txt && grep -q 'did you mean' err.txt"
check "--iso is required" bash -c "! '$voxray' mesh sphere.nrrd -o x.stl 2> err.txt && grep -qi 'iso' err.txt"

finish_checks "mesh cli"
