#!/usr/bin/env bash
# Renders the pictures the README shows, with the commands the README prints beside them.
#   scripts/make-readme-images.sh [VOXRAY_BINARY]    (default build/voxray)
set -euo pipefail
cd "$(dirname "$0")/.."
voxray=${1:-build/voxray}
out=docs/images
mkdir -p "$out"
"$voxray" render -q -o "$out/default.png"
"$voxray" render scenes/sphere-ortho.toml --width 320 --height 320 -q -o "$out/sphere-ortho.png"
"$voxray" render scenes/torus-lights.toml --width 320 --height 200 -q -o "$out/torus-lights.png"
"$voxray" render scenes/marschner-lobb.toml --width 320 --height 320 -q -o "$out/marschner-lobb.png"
if [ -d ../shared/data ]; then
  "$voxray" render scenes/ct-head.toml --width 480 --height 480 --spp 4 -q -o "$out/ct-head.png"
fi
echo "wrote $(ls "$out" | wc -l) images to $out"
