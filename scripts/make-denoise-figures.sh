#!/usr/bin/env bash
# The figures of docs/denoising.md: raw and denoised path renders at 4, 16, 64 and 256 spp of
# the cranium CT's automatic path scene and of scenes/hybrid.toml (mode path), their RMSE
# against a long render of each (the reference, made once and kept in OUT), with times; writes
# OUT/runs.csv, prints the Markdown table and writes the chart docs/images/denoise-rmse.svg.
#   scripts/make-denoise-figures.sh BUILD_DIR [OUT_DIR]
# Environment: CT (the cranium NRRD header; default ../shared/data/volumes/...), SIZE (WxH,
# default 320x240), REF_SPP (cranium reference, default 2048), HYBRID_SIZE (default 240x180),
# HYBRID_REF_SPP (default 1024), SPPS (default "4 16 64 256").
# The CT is GPL-2 third-party data (../shared/data/SOURCES.md): nothing of it is committed.
set -euo pipefail
build=$(cd "$1" && pwd)
out=${2:-/tmp/voxray-denoise}
repo=$(cd "$(dirname "$0")/.." && pwd)
ct=${CT:-$repo/../shared/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr}
spps=${SPPS:-4 16 64 256}
mkdir -p "$out"
voxray=$build/voxray

# render NAME SIZE SPP OUT.exr INPUT... -> seconds of the render phase
render() {
  local size=$1 spp=$2 exr=$3; shift 3
  "$voxray" render "$@" --mode path --width "${size%x*}" --height "${size#*x}" --spp "$spp" -o "$exr" -q --json |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["seconds"]["render"])'
}

echo "scene,kind,spp,seconds,exr" > "$out/runs.csv"
run_scene() {
  local name=$1 size=$2 ref_spp=$3; shift 3
  local ref=$out/$name-ref-$size-$ref_spp.exr
  [ -s "$ref" ] || render "$size" "$ref_spp" "$ref" "$@" > "$ref.seconds"
  echo "$name,reference,$ref_spp,$(cat "$ref.seconds"),$ref" >> "$out/runs.csv"
  for spp in $spps; do
    local raw=$out/$name-$spp.exr dn=$out/$name-$spp-denoised.exr
    local t_render t_post
    t_render=$(render "$size" "$spp" "$raw" "$@")
    t_post=$("$voxray" post "$raw" -o "$dn" --filter denoise --json | python3 -c 'import json, sys; print(json.load(sys.stdin)["seconds"])')
    echo "$name,raw,$spp,$t_render,$raw" >> "$out/runs.csv"
    echo "$name,denoised,$spp,$(python3 -c "print($t_render + $t_post)"),$dn" >> "$out/runs.csv"
    echo "$name $spp spp: render ${t_render}s, denoise ${t_post}s" >&2
  done
}

run_scene cranium "${SIZE:-320x240}" "${REF_SPP:-2048}" "$ct"
run_scene hybrid "${HYBRID_SIZE:-240x180}" "${HYBRID_REF_SPP:-1024}" "$repo/scenes/hybrid.toml"
mkdir -p "$repo/docs/images"
"$build/bench/denoise_figures" "$out/runs.csv" "$repo/docs/images/denoise-rmse.svg"
