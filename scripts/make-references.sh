#!/usr/bin/env bash
# Renders the reference images the render regression test compares against
# (tests/render/scene_regression_test.cpp), one reduced-size EXR per example scene.
#   scripts/make-references.sh [VOXRAY_BINARY]     (default build/voxray)
# Run it only when a change of method is intended, and say so in the commit.
set -euo pipefail
cd "$(dirname "$0")/.."
voxray=${1:-build/voxray}
render() {  # render SCENE WIDTH HEIGHT [MORE ARGS]
  local stem scene=$1 w=$2 h=$3
  shift 3
  stem=$(basename "$scene" .toml)
  "$voxray" render "scenes/$scene" --width "$w" --height "$h" "$@" -q -o "reference/$stem.exr"
  echo "reference/$stem.exr  <-  voxray render scenes/$scene --width $w --height $h $* -o reference/$stem.exr"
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
# The path-traced scenes: converged references (1024 samples per pixel; the test compares its
# own 16-sample render with them within their noise, tests/render/path_scene_regression_test.cpp).
render path-head.toml 160 120 --spp 1024
# The path tracer's unbiasedness test (tests/unit/path/convergence_test.cpp).
"$voxray" render tests/data/path/heterogeneous.toml --spp 65536 -q -o reference/path-heterogeneous.exr
echo "reference/path-heterogeneous.exr  <-  voxray render tests/data/path/heterogeneous.toml --spp 65536 -o reference/path-heterogeneous.exr"
# The same pre-classified, by null collisions: the truth of the analytic tracker's test.
"$voxray" render tests/data/path/heterogeneous.toml --spp 65536 --set 'volume.medium.classification="pre"' \
  --set 'volume.medium.tracking="delta"' -q -o reference/path-heterogeneous-pre.exr
echo "reference/path-heterogeneous-pre.exr  <-  the same with classification = \"pre\", tracking = \"delta\""
if [ -d ../shared/data ]; then
  render ct-head.toml 160 160
  render cranium-hybrid.toml 160 160
  render cranium-path.toml 128 128 --spp 1024
  render cranium-print.toml 200 120 --spp 1024
fi
