#!/usr/bin/env bash
# voxray's path tracer against Blender Cycles (CPU) on the cranium CT as a scattering fog
# (scenes/cranium-path.toml = ../shared/tools/cycles_peer/render.py's scene), measured in one
# run: RMSE against time for both, each against two converged references -- voxray's own
# (unbiased, REF_SPP samples) and Cycles' fine-step one (ray-march step 0.25, CYCLES_REF_SPP
# samples) -- the references' means, and the time voxray needs to reach Cycles' 64- and 256-spp
# RMSE. The headline compares each renderer against its own reference: voxray's reference is
# unbiased, Cycles' is its own method at a finer step, so neither is charged for the other's
# scene differences. Each renderer's RMSE is also fitted as RMSE^2 = b^2 + c/spp + c/ref_spp
# (bias floor b, per-sample variance c, the reference's own noise c/ref_spp), which gives the
# error without the reference's noise and the level where a renderer stops converging.
# Prints a table and writes OUT/path_vs_cycles.json.
#   bench/path_vs_cycles.sh [BUILD_DIR] [OUT_DIR]
#   needs: apt-get install blender python3-openvdb python3-openimageio python3-numpy, ../shared
# Environment: REF_SPP (default 4096), CYCLES_REF_SPP (1024), SIZE (256), SPPS ("1 4 16 64 256 1024"),
# CYCLES_SPPS ("16 64 256 1024"), KEEP_REFS=1 (reuse the references OUT holds from an earlier
# run of the same scene, each one found: the timed renders are redone, those references not). About 13
# minutes on 2 cores with the defaults, 4 with KEEP_REFS=1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
out=${2:-$PWD/path-vs-cycles}
peer=${CYCLES_PEER:-$here/../../shared/tools/cycles_peer}
scene=$here/../scenes/cranium-path.toml
size=${SIZE:-256}
ref_spp=${REF_SPP:-4096}
cycles_ref_spp=${CYCLES_REF_SPP:-1024}
spps=${SPPS:-"1 4 16 64 256 1024"}
cycles_spps=${CYCLES_SPPS:-"16 64 256 1024"}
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
# KEEP_REFS=1 keeps each reference OUT already holds (e.g. Cycles' after a change of voxray).
if [ "${KEEP_REFS:-0}" = 1 ] && [ -f voxray_ref.exr ]; then echo "(reusing voxray_ref.exr)" >&2
else voxray "$ref_spp" 1000 voxray_ref.exr; fi
if [ "${KEEP_REFS:-0}" = 1 ] && [ -f cycles_ref_step0.25.exr ]; then echo "(reusing cycles_ref_step0.25.exr)" >&2
else cycles "$cycles_ref_spp" 2 0.25 cycles_ref_step0.25.exr; fi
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
own = {"voxray": "rmse_vs_voxray_ref", "cycles": "rmse_vs_cycles_ref"}
ref_spp = {"voxray": float(sys.argv[1]), "cycles": float(sys.argv[2])}

def fit(renderer):
    # least squares of RMSE^2 = a + c/spp over spp >= 16, a = b^2 + c/ref_spp
    pts = [(1.0 / r["spp"], r[own[renderer]] ** 2) for r in rows if r["renderer"] == renderer and r["spp"] >= 16]
    if len(pts) < 2:
        return None
    x, y = np.array(pts).T
    c, a = np.polyfit(x, y, 1)
    b2 = max(a - c / ref_spp[renderer], 0.0)
    return {"bias_floor": math.sqrt(b2), "variance_per_sample": c}

def seconds_at(renderer, spp):
    # seconds = fixed cost + spp x cost per sample, fitted over spp >= 16
    pts = [(r["spp"], r["seconds"]) for r in rows if r["renderer"] == renderer and r["spp"] >= 16]
    x, y = np.array(pts, dtype=float).T
    per_spp, fixed = np.polyfit(x, y, 1)
    return fixed + per_spp * spp

fits = {k: fit(k) for k in own}
summary = {"reference_means": {"voxray": m_v, "cycles_step0.25": m_c}, "rows": rows, "fits": fits, "equal_rmse": []}
print("each against its own reference:")
for spp in (64, 256):
    c = next((r for r in rows if r["renderer"] == "cycles" and r["spp"] == spp), None)
    if not c:
        continue
    t = seconds_to_reach("voxray", c[own["cycles"]], own["voxray"])
    entry = {"cycles_spp": spp, "cycles_rmse": c[own["cycles"]], "cycles_s": c["seconds"], "voxray_s": t,
             "cycles_over_voxray": c["seconds"] / t if t else None}
    line = "  Cycles %4d spp: RMSE %.5f in %6.2f s; voxray reaches it in %s" % (
        spp, c[own["cycles"]], c["seconds"], "%.2f s: %.2fx faster" % (t, c["seconds"] / t) if t else "n/a (outside its range)")
    fv, fc = fits["voxray"], fits["cycles"]
    if fv and fc:
        # the same without either reference's noise, from the fits
        e2 = fc["bias_floor"] ** 2 + fc["variance_per_sample"] / spp
        n_v = fv["variance_per_sample"] / (e2 - fv["bias_floor"] ** 2) if e2 > fv["bias_floor"] ** 2 else None
        t_v = seconds_at("voxray", n_v) if n_v else None
        t_c = seconds_at("cycles", spp)
        entry.update(noise_free_cycles_rmse=math.sqrt(e2), noise_free_voxray_spp=n_v, noise_free_ratio=t_c / t_v if t_v else None)
        line += "; without the references' noise %.5f: voxray %.0f spp, %.2fx" % (math.sqrt(e2), n_v, t_c / t_v) if t_v else ""
    summary["equal_rmse"].append(entry)
    print(line)
for k, f in fits.items():
    if f:
        print("  %-7s bias floor %.5f, per-sample standard deviation %.4f (RMSE^2 = b^2 + c/spp fitted over spp >= 16)"
              % (k, f["bias_floor"], math.sqrt(f["variance_per_sample"])))
print("against the other's reference (scene differences included):")
for spp in (64, 256):
    c = next((r for r in rows if r["renderer"] == "cycles" and r["spp"] == spp), None)
    if not c:
        continue
    t = seconds_to_reach("voxray", c["rmse_vs_voxray_ref"], "rmse_vs_voxray_ref")
    print("  Cycles %4d spp: RMSE %.5f vs voxray's reference in %.2f s; voxray reaches it in %s" % (
        spp, c["rmse_vs_voxray_ref"], c["seconds"], "%.2f s" % t if t else "n/a"))
paths = [r["paths_per_second"] for r in rows if r["renderer"] == "voxray"]
print("voxray: %.2f M paths/s (median of its renders)" % (sorted(paths)[len(paths) // 2] * 1e-6))
json.dump(summary, open("path_vs_cycles.json", "w"), indent=1)
PY
