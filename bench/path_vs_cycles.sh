#!/usr/bin/env bash
# voxray's path tracer against Blender Cycles (CPU) on the cranium CT as a scattering fog
# (scenes/cranium-path.toml = ../shared/tools/cycles_peer/render.py's scene), measured in one
# run: RMSE against time for both, each against two converged references -- voxray's own
# (unbiased, REF_SPP samples) and Cycles' fine-step one (ray-march step 0.25, CYCLES_REF_SPP
# samples) -- the references' means, and the time each needs to reach Cycles' 64- and 256-spp
# RMSE. Prints a table and writes OUT/path_vs_cycles.json.
#   bench/path_vs_cycles.sh [BUILD_DIR] [OUT_DIR]
#   needs: apt-get install blender python3-openvdb python3-openimageio python3-numpy, ../shared
# Environment: REF_SPP (default 4096), CYCLES_REF_SPP (1024), SIZE (256), SPPS ("1 4 16 64 256"),
# CYCLES_SPPS ("16 64 256"). About 40 minutes on 2 cores with the defaults.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
out=${2:-$PWD/path-vs-cycles}
peer=${CYCLES_PEER:-$here/../../shared/tools/cycles_peer}
scene=$here/../scenes/cranium-path.toml
size=${SIZE:-256}
ref_spp=${REF_SPP:-4096}
cycles_ref_spp=${CYCLES_REF_SPP:-1024}
spps=${SPPS:-"1 4 16 64 256"}
cycles_spps=${CYCLES_SPPS:-"16 64 256"}
[ -x "$build/voxray" ] || { echo "path_vs_cycles: build voxray first ($build/voxray)" >&2; exit 2; }
[ -f "$peer/render.py" ] || { echo "path_vs_cycles: no Cycles peer at $peer (set CYCLES_PEER)" >&2; exit 2; }
command -v blender >/dev/null && /usr/bin/python3 -c "import pyopenvdb, OpenImageIO, numpy" 2>/dev/null ||
  { echo "path_vs_cycles: needs 'apt-get install blender python3-openvdb python3-openimageio python3-numpy'" >&2; exit 2; }
mkdir -p "$out"
cd "$out"
[ -f cranium.vdb ] || /usr/bin/python3 "$peer/make_vdb.py" cranium.vdb >/dev/null
threads=$(nproc)
: > times.jsonl

cycles() {  # spp seed step out
  blender -b -P "$peer/render.py" -- --spp "$1" --size "$size" --seed "$2" --step "$3" --vdb cranium.vdb --out "$4" 2>&1 |
    grep '^{' | sed 's/^{/{"renderer":"cycles",/' | tee -a times.jsonl
}
voxray() {  # spp seed out
  "$build/voxray" render "$scene" --spp "$1" --set "film.seed=$2" --width "$size" --height "$size" --threads "$threads" \
    -o "$3" --json | /usr/bin/python3 -c '
import json, sys
j = json.load(sys.stdin)
# As Cycles is timed (scene sync + volume load + tracing): loading and building included.
s = j["seconds"]
print(json.dumps({"renderer": "voxray", "spp": j["spp"], "seconds": round(s["load"] + s["build"] + s["render"], 3),
                  "render_seconds": round(s["render"], 3), "out": j["output"].split("/")[-1],
                  "paths_per_second": round(j["path"]["paths_per_second"]), "scatter_events": j["path"]["scatter_events"]}))' |
    tee -a times.jsonl
}

echo "references: voxray $ref_spp spp, Cycles $cycles_ref_spp spp at step 0.25 ($size x $size, $threads threads)" >&2
voxray "$ref_spp" 1000 voxray_ref.exr
cycles "$cycles_ref_spp" 2 0.25 cycles_ref_step0.25.exr
for n in $spps; do voxray "$n" 1 "voxray_s$n.exr"; done
for n in $cycles_spps; do cycles "$n" 0 1.0 "cycles_s$n.exr"; done

/usr/bin/python3 - "$ref_spp" "$cycles_ref_spp" <<'PY'
import json, math, sys
import numpy as np
import OpenImageIO as oiio

def rgb(p):
    return oiio.ImageBuf(p).get_pixels(oiio.FLOAT)[..., :3].astype(np.float64)

refs = {"voxray_ref": rgb("voxray_ref.exr"), "cycles_ref": rgb("cycles_ref_step0.25.exr")}
runs = [json.loads(l) for l in open("times.jsonl")]
rows = []
for r in runs:
    if r["out"].startswith(("voxray_ref", "cycles_ref")):
        continue
    img = rgb(r["out"])
    row = dict(r, mean=float(img.mean()))
    for name, ref in refs.items():
        row["rmse_vs_" + name] = float(np.sqrt(((img - ref) ** 2).mean()))
    rows.append(row)

def seconds_to_reach(renderer, target, key):
    # log-log interpolation of RMSE against seconds between the renders that bracket target
    pts = sorted((r["seconds"], r[key]) for r in rows if r["renderer"] == renderer)
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 >= target >= e1:
            w = (math.log(e0) - math.log(target)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None

m_v, m_c = float(refs["voxray_ref"].mean()), float(refs["cycles_ref"].mean())
print("reference means: voxray %s spp %.5f, Cycles %s spp step 0.25 %.5f: voxray / Cycles = %.4f (%+.2f %%)"
      % (sys.argv[1], m_v, sys.argv[2], m_c, m_v / m_c, 100 * (m_v / m_c - 1)))
print("%-7s %5s %9s %10s %13s %13s %9s" % ("", "spp", "seconds", "s per spp", "RMSE vs vox", "RMSE vs cyc", "mean"))
for r in rows:
    print("%-7s %5d %9.2f %10.4f %13.5f %13.5f %9.5f" % (r["renderer"], r["spp"], r["seconds"], r["seconds"] / r["spp"],
          r["rmse_vs_voxray_ref"], r["rmse_vs_cycles_ref"], r["mean"]))
summary = {"reference_means": {"voxray": m_v, "cycles_step0.25": m_c}, "rows": rows, "equal_rmse": []}
for spp in (64, 256):
    c = next((r for r in rows if r["renderer"] == "cycles" and r["spp"] == spp), None)
    if not c:
        continue
    for key in ("rmse_vs_voxray_ref", "rmse_vs_cycles_ref"):
        t = seconds_to_reach("voxray", c[key], key)
        ratio = c["seconds"] / t if t else None
        summary["equal_rmse"].append({"cycles_spp": spp, "against": key[8:], "cycles_rmse": c[key], "cycles_s": c["seconds"],
                                      "voxray_s": t, "cycles_over_voxray": ratio})
        print("Cycles %d spp: RMSE %.5f (vs %s) in %.2f s; voxray reaches it in %s s: %s" % (
            spp, c[key], key[8:], c["seconds"], "%.2f" % t if t else "n/a (outside its range)",
            "%.2fx faster" % ratio if ratio else ""))
paths = [r["paths_per_second"] for r in rows if r["renderer"] == "voxray"]
print("voxray: %.2f M paths/s (median of its renders)" % (sorted(paths)[len(paths) // 2] * 1e-6))
json.dump(summary, open("path_vs_cycles.json", "w"), indent=1)
PY
