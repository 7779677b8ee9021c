#!/usr/bin/env bash
# voxray's DVR against VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper) on the very same
# 256^3 volumes (and the real cranium CT of ../shared when present; CT_SCAN=path picks another,
# CT_SCAN= none), image size (512^2), sample distance (0.5 voxel), transfer function, camera and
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
# The real scan beside the phantoms, when ../shared has it (CT_SCAN= to skip, or another scan).
ct=${CT_SCAN-$here/../../shared/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr}
ct_args=()
[ -n "$ct" ] && [ -f "$ct" ] && ct_args=(--volume "$ct")
"$build/bench/dvr" --json --dvr-only --frames 5 --threads "$threads" --write-raw "$tmp" "${ct_args[@]}" > "$tmp/voxray.jsonl"
# One VTK run per (volume, shading), on the raw voxels bench/dvr wrote, with their dims and spacing.
/usr/bin/python3 - "$tmp/voxray.jsonl" <<'PY' > "$tmp/vtk_runs.txt"
import json, sys
dtypes = {"u8": "uint8", "u16": "uint16", "i16": "int16", "f32": "float32"}
for v in (json.loads(l) for l in open(sys.argv[1])):
    if v.get("bench") != "dvr": continue
    raw = "ct.raw" if v["type"] == "ct" else "phantom_%s.raw" % v["type"]
    print(v["type"], raw, *v["dims"], dtypes[v["voxel_type"]], ",".join("%.7g" % s for s in v["spacing"]),
          "--shade" if v["shading"] else "")
PY
while read -r type raw nx ny nz dtype spacing shade; do
  xvfb-run -a /usr/bin/python3 "$vtk_dvr" "$tmp/$raw" "$nx" "$ny" "$nz" "$dtype" "$tmp/vtk_$type$shade.png" \
    --size 512 --frames 5 --threads "$threads" --spacing "$spacing" $shade | sed "s/^{/{\"type\":\"$type\",/" >> "$tmp/vtk.jsonl"
done < "$tmp/vtk_runs.txt"
/usr/bin/python3 - "$tmp/voxray.jsonl" "$tmp/vtk.jsonl" <<'PY'
import json, sys
vox = [v for v in (json.loads(l) for l in open(sys.argv[1])) if v.get("bench") == "dvr"]
vtk = [json.loads(l) for l in open(sys.argv[2])]
print("256^3 Shepp-Logan phantom (u8, u16)%s, 512x512, sample distance 0.5 voxel, %d threads, median of 5 frames"
      % (" and the cranium CT (ct, %dx%dx%d i16)" % tuple(next(v["dims"] for v in vox if v["type"] == "ct"))
         if any(v["type"] == "ct" for v in vox) else "", vox[0]["threads"]))
print("%-5s %-8s %12s %12s %14s %18s" % ("type", "shading", "voxray s", "VTK s", "VTK / voxray", "Msamples/s/core"))
for v in vox:
    peer = next(p for p in vtk if p["type"] == v["type"] and p["shade"] == v["shading"])
    print("%-5s %-8s %12.4f %12.4f %14.2f %18.1f" % (v["type"], "on" if v["shading"] else "off", v["frame_s"], peer["frame_s"],
                                                   peer["frame_s"] / v["frame_s"], v["samples_per_s_per_core"] * 1e-6))
PY
