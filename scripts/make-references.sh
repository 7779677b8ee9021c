#!/usr/bin/env bash
# Renders the reference images the render regression test compares against
# (tests/render/scene_regression_test.cpp), one reduced-size EXR per example scene.
#   scripts/make-references.sh [VOXRAY_BINARY]     (default build/voxray)
# Run it only when a change of method is intended, and say so in the commit.
set -euo pipefail
cd "$(dirname "$0")/.."
voxray=${1:-build/voxray}
render() {  # render SCENE WIDTH HEIGHT
  local stem
  stem=$(basename "$1" .toml)
  "$voxray" render "scenes/$1" --width "$2" --height "$3" -q -o "reference/$stem.exr"
  echo "reference/$stem.exr  <-  voxray render scenes/$1 --width $2 --height $3 -o reference/$stem.exr"
}
render default.toml 160 120
render sphere-ortho.toml 160 160
render torus-lights.toml 160 100
render marschner-lobb.toml 160 160
render csg-plate.toml 160 160
render hybrid.toml 160 120
render voxelized-sphere.toml 160 80
render colour-ramp.toml 160 108
render adaptive-dvr.toml 160 160
render post-edges.toml 160 160
render focus-context.toml 160 120
render multifield.toml 160 120
if [ -d ../shared/data ]; then
  render ct-head.toml 160 160
  render cranium-hybrid.toml 160 160
fi
