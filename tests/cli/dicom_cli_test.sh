#!/usr/bin/env bash
# End-to-end checks of DICOM input: a folder with two series (a 32^3 CT of a dense ball in
# shuffled file names, and a 3-slice scout) written here by a small stdlib-Python writer;
# `voxray info DIR` lists both and describes the largest CT; --series picks by number and UID;
# `voxray render DIR` writes an image; a missing slice is an error naming the gap.
#   tests/cli/dicom_cli_test.sh VOXRAY_BINARY [SOURCE_DIR]
set -uo pipefail
voxray=$1
source "$(dirname "$0")/check_lib.sh"
cd "$work"

python3 - <<'PY'
import os, random, struct
def el(g, e, vr, v):
    if isinstance(v, str):
        v = v.encode()
        if len(v) % 2: v += b"\0" if vr == b"UI" else b" "
    if vr in (b"OB", b"OW"): return struct.pack("<HH2sHI", g, e, vr, 0, len(v)) + v
    return struct.pack("<HH2sH", g, e, vr, len(v)) + v
us = lambda v: struct.pack("<H", v)
def write(path, uid, desc, inst, n, z, px):
    meta = (el(2, 1, b"OB", b"\0\1") + el(2, 2, b"UI", "1.2.840.10008.5.1.4.1.1.2")
            + el(2, 3, b"UI", uid + "." + str(inst)) + el(2, 0x10, b"UI", "1.2.840.10008.1.2.1"))
    ds = (el(8, 0x16, b"UI", "1.2.840.10008.5.1.4.1.1.2") + el(8, 0x18, b"UI", uid + "." + str(inst))
          + el(8, 0x60, b"CS", "CT") + el(8, 0x103E, b"LO", desc) + el(0x20, 0xE, b"UI", uid)
          + el(0x20, 0x13, b"IS", str(inst)) + el(0x20, 0x32, b"DS", "-16\\-16\\%g" % z)
          + el(0x20, 0x37, b"DS", "1\\0\\0\\0\\1\\0") + el(0x28, 2, b"US", us(1))
          + el(0x28, 4, b"CS", "MONOCHROME2") + el(0x28, 0x10, b"US", us(n)) + el(0x28, 0x11, b"US", us(n))
          + el(0x28, 0x30, b"DS", "1\\1") + el(0x28, 0x100, b"US", us(16)) + el(0x28, 0x101, b"US", us(12))
          + el(0x28, 0x102, b"US", us(11)) + el(0x28, 0x103, b"US", us(0))
          + el(0x28, 0x1052, b"DS", "-1024") + el(0x28, 0x1053, b"DS", "1")
          + el(0x7FE0, 0x10, b"OW", struct.pack("<%dH" % len(px), *px)))
    open(path, "wb").write(b"\0" * 128 + b"DICM" + el(2, 0, b"UL", struct.pack("<I", len(meta))) + meta + ds)
os.makedirs("ct")
n = 32
names = list(range(n)); random.Random(3).shuffle(names)
for k in range(n):
    px = [2024 if (i - 15.5) ** 2 + (j - 15.5) ** 2 + (k - 15.5) ** 2 < 100 else 24 for j in range(n) for i in range(n)]
    write("ct/img%04d" % names[k], "1.2.826.0.1.3680043.2.1125.5", "ball", k + 1, n, 1.0 * k, px)
for k in range(3):
    write("ct/scout%d" % k, "1.2.826.0.1.3680043.2.1125.6", "scout", k + 1, 8, 5.0 * k, [1000] * 64)
PY

check "info lists both series" bash -c "'$voxray' info ct > info.txt && grep -q '1.2.826.0.1.3680043.2.1125.5.*32 x 32 x 32 slices.*ball' info.txt && grep -q '1.2.826.0.1.3680043.2.1125.6.*8 x 8 x 3 slices.*scout' info.txt && grep -q 'format:      DICOM' info.txt && grep -q 'dimensions:  32 x 32 x 32' info.txt"
check "info --json: HU range, LPS, spacing from positions" bash -c "'$voxray' info ct --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j[\"format\"] == \"DICOM\" and len(j[\"dicom_series\"]) == 2, j
assert j[\"min\"] == -1000 and j[\"max\"] == 1000, (j[\"min\"], j[\"max\"])
assert j[\"type\"] == \"i16\" and j[\"space\"] == \"left-posterior-superior\", j
assert j[\"spacing_mm\"] == [1, 1, 1] and j[\"origin_mm\"] == [-16, -16, 0], j'"
check "the choice is printed on stderr" bash -c "'$voxray' info ct 2>&1 >/dev/null | grep -q 'DICOM series 1 of 2'"
check "--quiet hides the choice" bash -c "test -z \"\$('$voxray' info ct --json 2>&1 >/dev/null)\""
check "--series 2 picks the scout" bash -c "'$voxray' info ct --series 2 | grep -q 'dimensions:  8 x 8 x 3'"
check "--series UID" bash -c "'$voxray' info ct --series 1.2.826.0.1.3680043.2.1125.6 | grep -q 'dimensions:  8 x 8 x 3'"
check "an unknown --series lists the known ones" bash -c "! '$voxray' info ct --series 7 2> err.txt && grep -q \"no series '7'\" err.txt && grep -q scout err.txt"
check "render DIR writes an image" bash -c "'$voxray' render ct -o ct.png --width 64 --height 48 --spp 1 -q && test -s ct.png"
check "a .dcm file renders as a volume too" bash -c "cp ct/img0003 one.dcm && '$voxray' info one.dcm | grep -q 'dimensions:  32 x 32 x 1'"
for cmd in render compare thickness porosity info; do
  check "$cmd takes --series and --dicom-resample" bash -c "'$voxray' $cmd --help | grep -q -- '--series' && '$voxray' $cmd --help | grep -q -- '--dicom-resample'"
done
# The analyses take the folder wherever they take a volume: the ball's own iso-surface compares
# within tolerance, its wall thickness and porosity reports are written.
check "mesh DIR, then compare DIR MESH passes" bash -c "
  '$voxray' mesh ct --iso 0 -q -o ball.stl && '$voxray' compare ct ball.stl --iso 0 -q -o cmp && test -s cmp/report.html"
check "thickness DIR writes its report" bash -c "
  '$voxray' thickness ct --iso 0 -q -o th; rc=\$?; test \$rc -eq 0 -o \$rc -eq 3 && test -s th/report.html"
check "porosity DIR writes its report" bash -c "
  '$voxray' porosity ct --iso 0 -q -o po; rc=\$?; test \$rc -eq 0 -o \$rc -eq 3 && test -s po/report.html"
rm -f ct/img0010
check "a missing slice is an error naming the gap" bash -c "! '$voxray' info ct 2> err.txt && grep -q 'missing slice' err.txt && grep -q -- '--dicom-resample' err.txt"
check "--dicom-resample reads it with a warning" bash -c "'$voxray' info ct --dicom-resample 2> err.txt | grep -q 'dimensions:  32 x 32 x 32' && grep -q 'warning' err.txt"
finish_checks dicom_cli_test
