#!/usr/bin/env bash
# bench/mpi.sh BUILD_DIR [RUNS]: strong scaling of a path-traced still over MPI ranks on this
# machine (docs/distributed.md). Renders tests/data/path/heterogeneous.toml (256x192, 128 spp)
# as one process with 1 thread and with all cores, and under mpirun with 1, 2 and 3 ranks; the
# configurations with more ranks x threads than cores are marked oversubscribed. Per
# configuration: the median render time of RUNS (default 3), the speed-up over one thread, the
# efficiency per core used (speed-up / min(ranks x threads, cores)) and against the one-process
# render on all cores (the target: >= 0.9 with ranks x threads = cores), rank 0's time answering
# the chunks (per chunk) and sending each pass's film to the ranks. Prints a table, and JSON
# lines with --json.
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
args=(render "$scene" --set film.width=${VOXRAY_BENCH_WIDTH:-256} --set film.height=${VOXRAY_BENCH_HEIGHT:-192} --spp ${VOXRAY_BENCH_SPP:-128} -q --json -o "$work/out.exr")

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

python3 - "$work" "$cores" "$json" <<'PY'
import json, statistics, sys
work, cores, as_json = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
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
    rows[label] = (ranks, threads, t, [r["seconds"]["render"] for r in runs], d)
one = rows["plain-1"][2]
all_cores = rows["plain-all"][2]
if not as_json:
    print(f"bench/mpi: path-traced still, 256x192, 128 spp, {cores} cores, median of {len(rows['plain-1'][3])} runs")
    print(f"{'config':<12} {'ranks':>5} {'threads':>7} {'render s':>9} {'runs':>20} {'speed-up':>8} {'eff/core':>8} "
          f"{'vs 1 proc':>9} {'chunks':>7} {'serve ms/chunk':>14} {'share s':>8}")
for label, ranks, threads in configs:
    r, th, t, all_t, d = rows[label]
    used = min(ranks * th, cores)
    speedup = one / t
    eff = speedup / used
    vs_proc = all_cores / t if ranks * th == cores or label == "plain-all" else float("nan")
    chunks = statistics.median(x.get("chunks_sent", 0) for x in d)
    per_chunk = statistics.median(x.get("serve_seconds_per_chunk", 0) for x in d) * 1e3
    share = statistics.median(x.get("share_seconds", 0) for x in d)
    over = ranks * th > cores
    if as_json:
        print(json.dumps({"bench": "mpi", "config": label, "ranks": ranks, "threads": th, "cores": cores,
                          "oversubscribed": over, "render_s": t, "runs_s": all_t, "speedup_vs_1_thread": speedup,
                          "efficiency_per_core": eff, "vs_one_process_all_cores": vs_proc, "chunks_sent": chunks,
                          "serve_ms_per_chunk": per_chunk, "share_s": share}))
    else:
        runs_s = ",".join(f"{x:.2f}" for x in all_t)
        print(f"{label:<12} {ranks:>5} {th:>7} {t:>9.3f} {runs_s:>20} {speedup:>8.2f} {eff:>8.2f} "
              f"{vs_proc:>9.2f} {chunks:>7.0f} {per_chunk:>14.3f} {share:>8.3f}" + ("  (oversubscribed)" if over else ""))
PY
