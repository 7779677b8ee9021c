#!/usr/bin/env bash
# bench/mpi.sh BUILD_DIR [RUNS]: strong scaling of a path-traced still and of a sweep over MPI
# ranks on this machine (docs/distributed.md). Renders tests/data/path/heterogeneous.toml (640x480, 32 spp)
# as one process with 1 thread and with all cores, and under mpirun with 1, 2 and 3 ranks; the
# configurations with more ranks x threads than cores are marked oversubscribed. Per
# configuration: the median render time of RUNS (default 3), the speed-up over one thread, the
# efficiency per core used (speed-up / min(ranks x threads, cores)) and against the one-process
# render on all cores (the target: >= 0.9 with ranks x threads = cores), rank 0's time answering
# the chunks (per chunk, and in all: receiving the workers' pixels, i.e. gathering the film),
# telling the ranks its decision after each pass, and writing the image. Then the same for
# `voxray sweep` of 8 combinations of that scene (wall-clock time of the whole command: the
# reference, shared by tiles, and the combinations, one per rank at a time). Prints tables, and
# JSON lines with --json. VOXRAY_BENCH_WIDTH / _HEIGHT / _SPP change the still's size and samples.
set -euo pipefail
build=${1:?usage: bench/mpi.sh BUILD_DIR [RUNS] [--json]}
runs=${2:-3}
json=0
[ "${3:-}" = --json ] && json=1
voxray=$(realpath "$build/voxray")
src=$(cd "$(dirname "$0")/.." && pwd)
scene=$src/tests/data/path/heterogeneous.toml
cores=$(nproc)
command -v mpirun >/dev/null || { echo "bench/mpi: mpirun not found (Debian: openmpi-bin)"; exit 1; }
mpi_flags=(--allow-run-as-root --oversubscribe --bind-to none)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
width=${VOXRAY_BENCH_WIDTH:-640} height=${VOXRAY_BENCH_HEIGHT:-480} spp=${VOXRAY_BENCH_SPP:-32}
args=(render "$scene" --set film.width=$width --set film.height=$height --spp $spp -q --json -o "$work/out.exr")
sweep=(sweep "$scene" --set film.width=256 --set film.height=192 --reference-spp 64 --vary film.spp=8,16,24,32
       --vary volume.step=0.5,1 --repeats 1 -q -o "$work/sweep")

# label ranks threads: one JSON per run in $work/label.json (ranks 0 = no mpirun)
run() {
  local label=$1 ranks=$2 threads=$3
  : > "$work/$label.json"
  for _ in $(seq 1 "$runs"); do
    if [ "$ranks" = 0 ]; then "$voxray" "${args[@]}" --threads "$threads" >> "$work/$label.json"
    else mpirun "${mpi_flags[@]}" -np "$ranks" "$voxray" "${args[@]}" --threads "$threads" >> "$work/$label.json"; fi
  done
}
run plain-1 0 1
run plain-all 0 "$cores"
run mpi-1 1 "$cores"
run mpi-2 2 $(( cores / 2 > 0 ? cores / 2 : 1 ))
run mpi-2x-all 2 "$cores"
run mpi-3 3 1
# The sweep: seconds of the whole command per run, in $work/sweep-label.txt
run_sweep() {
  local label=$1 ranks=$2 threads=$3
  : > "$work/sweep-$label.txt"
  for _ in $(seq 1 "$runs"); do
    local t0 t1
    t0=$(date +%s.%N)
    if [ "$ranks" = 0 ]; then "$voxray" "${sweep[@]}" --threads "$threads"
    else mpirun "${mpi_flags[@]}" -np "$ranks" "$voxray" "${sweep[@]}" --threads "$threads"; fi
    t1=$(date +%s.%N)
    echo "$t0 $t1" | awk '{print $2 - $1}' >> "$work/sweep-$label.txt"
  done
}
run_sweep plain-1 0 1
run_sweep plain-all 0 "$cores"
run_sweep mpi-2 2 $(( cores / 2 > 0 ? cores / 2 : 1 ))
run_sweep mpi-3 3 1

python3 - "$work" "$cores" "$json" "$width" "$height" "$spp" <<'PY'
import json, statistics, sys
work, cores, as_json = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
width, height, spp = sys.argv[4:7]
configs = [("plain-1", 1, 1), ("plain-all", 1, cores), ("mpi-1", 1, cores), ("mpi-2", 2, max(1, cores // 2)),
           ("mpi-2x-all", 2, cores), ("mpi-3", 3, 1)]
def documents(text):  # the runs' JSON objects, one after another (each may span lines)
    decoder, at, out = json.JSONDecoder(), 0, []
    while True:
        at = text.find("{", at)
        if at < 0:
            return out
        doc, at = decoder.raw_decode(text, at)
        out.append(doc)
rows = {}
for label, ranks, threads in configs:
    runs = documents(open(f"{work}/{label}.json").read())
    t = statistics.median(r["seconds"]["render"] for r in runs)
    d = [r.get("distributed", {}) for r in runs]
    rows[label] = (ranks, threads, t, [r["seconds"]["render"] for r in runs], d,
                   statistics.median(r["seconds"]["write"] for r in runs))
one = rows["plain-1"][2]
all_cores = rows["plain-all"][2]
if not as_json:
    print(f"bench/mpi: path-traced still, {width}x{height}, {spp} spp, {cores} cores, median of {len(rows['plain-1'][3])} runs")
    print(f"{'config':<12} {'ranks':>5} {'threads':>7} {'render s':>9} {'runs':>20} {'speed-up':>8} {'eff/core':>8} "
          f"{'vs 1 proc':>9} {'chunks':>7} {'serve ms/chunk':>14} {'gather s':>8} {'share s':>8} {'write s':>8}")
for label, ranks, threads in configs:
    r, th, t, all_t, d, write = rows[label]
    used = min(ranks * th, cores)
    speedup = one / t
    eff = speedup / used
    vs_proc = all_cores / t if ranks * th == cores or label == "plain-all" else float("nan")
    chunks = statistics.median(x.get("chunks_sent", 0) for x in d)
    per_chunk = statistics.median(x.get("serve_seconds_per_chunk", 0) for x in d) * 1e3
    share = statistics.median(x.get("share_seconds", 0) for x in d)
    gather = statistics.median(x.get("serve_seconds", 0) for x in d)
    over = ranks * th > cores
    if as_json:
        print(json.dumps({"bench": "mpi", "config": label, "ranks": ranks, "threads": th, "cores": cores,
                          "oversubscribed": over, "render_s": t, "runs_s": all_t, "speedup_vs_1_thread": speedup,
                          "efficiency_per_core": eff, "vs_one_process_all_cores": vs_proc, "chunks_sent": chunks,
                          "serve_ms_per_chunk": per_chunk, "gather_s": gather, "share_s": share,
                          "write_s": write}))
    else:
        runs_s = ",".join(f"{x:.2f}" for x in all_t)
        print(f"{label:<12} {ranks:>5} {th:>7} {t:>9.3f} {runs_s:>20} {speedup:>8.2f} {eff:>8.2f} "
              f"{vs_proc:>9.2f} {chunks:>7.0f} {per_chunk:>14.3f} {gather:>8.3f} {share:>8.3f} {write:>8.3f}"
              + ("  (oversubscribed)" if over else ""))

# The sweep's table.
configs = [("plain-1", 1, 1), ("plain-all", 1, cores), ("mpi-2", 2, max(1, cores // 2)), ("mpi-3", 3, 1)]
sweeps = {label: [float(x) for x in open(f"{work}/sweep-{label}.txt").read().split()] for label, _, _ in configs}
one, all_cores = statistics.median(sweeps["plain-1"]), statistics.median(sweeps["plain-all"])
if not as_json:
    print(f"\nbench/mpi: sweep of 8 combinations (256x192, spp 8-32 x 2 steps, reference 64 spp), seconds of the whole command")
    print(f"{'config':<12} {'ranks':>5} {'threads':>7} {'sweep s':>9} {'runs':>20} {'speed-up':>8} {'eff/core':>8} {'vs 1 proc':>9}")
for label, ranks, th in configs:
    t = statistics.median(sweeps[label])
    used = min(ranks * th, cores)
    over = ranks * th > cores
    vs_proc = all_cores / t if ranks * th == cores else float("nan")
    if as_json:
        print(json.dumps({"bench": "mpi-sweep", "config": label, "ranks": ranks, "threads": th, "cores": cores,
                          "oversubscribed": over, "sweep_s": t, "runs_s": sweeps[label], "speedup_vs_1_thread": one / t,
                          "efficiency_per_core": one / t / used, "vs_one_process_all_cores": vs_proc}))
    else:
        runs_s = ",".join(f"{x:.2f}" for x in sweeps[label])
        print(f"{label:<12} {ranks:>5} {th:>7} {t:>9.3f} {runs_s:>20} {one / t:>8.2f} {one / t / used:>8.2f} {vs_proc:>9.2f}"
              + ("  (oversubscribed)" if over else ""))
PY
