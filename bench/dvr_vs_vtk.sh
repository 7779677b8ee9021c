#!/usr/bin/env bash
# voxray's DVR against VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper) on the very same
# 256^3 volumes, image size (512^2), sample distance (0.5 voxel), transfer function, camera and
# thread count, measured in one run. Prints both times and the ratio VTK / voxray (> 1: voxray
# is faster).
#   bench/dvr_vs_vtk.sh [BUILD_DIR]     (default build/; needs python3-vtk9 xvfb)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
vtk_dvr=${VTK_DVR:-$here/../../shared/tools/vtk_dvr.py}
[ -x "$build/bench/dvr" ] || { echo "dvr_vs_vtk: build bench/dvr first ($build/bench/dvr)" >&2; exit 2; }
[ -f "$vtk_dvr" ] || { echo "dvr_vs_vtk: no $vtk_dvr (set VTK_DVR)" >&2; exit 2; }
command -v xvfb-run >/dev/null && /usr/bin/python3 -c "import vtk" 2>/dev/null ||
  { echo "dvr_vs_vtk: needs 'apt-get install python3-vtk9 xvfb'" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
threads=$(nproc)
"$build/bench/dvr" --json --frames 5 --threads "$threads" --write-raw "$tmp" > "$tmp/voxray.jsonl"
for t in u8 u16; do
  dtype=uint8; [ $t = u16 ] && dtype=uint16
  for shade in "" --shade; do
    xvfb-run -a /usr/bin/python3 "$vtk_dvr" "$tmp/phantom_$t.raw" 256 256 256 $dtype "$tmp/vtk_$t$shade.png" \
      --size 512 --frames 5 --threads "$threads" $shade | sed "s/^{/{\"type\":\"$t\",/" >> "$tmp/vtk.jsonl"
  done
done
/usr/bin/python3 - "$tmp/voxray.jsonl" "$tmp/vtk.jsonl" <<'PY'
import json, sys
vox = [v for v in (json.loads(l) for l in open(sys.argv[1])) if v.get("bench") == "dvr"]
vtk = [json.loads(l) for l in open(sys.argv[2])]
print("256^3 Shepp-Logan phantom, 512x512, sample distance 0.5 voxel, %d threads, median of 5 frames" % vox[0]["threads"])
print("%-5s %-8s %12s %12s %14s" % ("type", "shading", "voxray s", "VTK s", "VTK / voxray"))
for v in vox:
    peer = next(p for p in vtk if p["type"] == v["type"] and p["shade"] == v["shading"])
    print("%-5s %-8s %12.4f %12.4f %14.2f" % (v["type"], "on" if v["shading"] else "off", v["frame_s"], peer["frame_s"],
                                            peer["frame_s"] / v["frame_s"]))
PY
