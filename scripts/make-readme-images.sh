#!/usr/bin/env bash
# Renders the pictures the README shows, with the commands the README prints beside them.
#   scripts/make-readme-images.sh [VOXRAY_BINARY]    (default build/voxray)
set -euo pipefail
cd "$(dirname "$0")/.."
voxray=${1:-build/voxray}
out=docs/images
mkdir -p "$out"
"$voxray" render -q -o "$out/default.png"
# The path tracer's still from a fresh clone (256 spp; a minute or two).
"$voxray" render scenes/path-head.toml -q -o "$out/path-head.png"
"$voxray" render scenes/sphere-ortho.toml --width 320 --height 320 -q -o "$out/sphere-ortho.png"
"$voxray" render scenes/torus-lights.toml --width 320 --height 200 -q -o "$out/torus-lights.png"
"$voxray" render scenes/marschner-lobb.toml --width 320 --height 320 -q -o "$out/marschner-lobb.png"
"$voxray" render scenes/hybrid.toml --width 480 --height 360 --spp 4 -q -o "$out/hybrid.png"
"$voxray" render scenes/voxelized-sphere.toml --width 480 --height 240 --spp 4 -q -o "$out/voxelized-sphere.png"
"$voxray" render scenes/focus-context.toml --width 480 --height 360 -q -o "$out/focus-context.png"
"$voxray" render scenes/multifield.toml --width 480 --height 360 -q -o "$out/multifield.png"
"$voxray" render scenes/csg-plate.toml --width 320 --height 320 --set 'camera.position=[14,-18,-26]' --set camera.view_height=30 -q -o "$out/csg-plate.png"
# docs/colour.md: the same ramp with film.colour = rgb (left) and luv (right).
tmp=$(mktemp -d)
# voxray mill on the example: the part coloured by residue thickness over the allowance.
"$voxray" mill scenes/mill-pocket-boss.toml -q -o "$tmp/mill" || true  # exit 3 would still write the report
cp "$tmp/mill/part.png" "$out/mill-residue.png"
for mode in rgb luv; do
  "$voxray" render scenes/colour-ramp.toml --set film.colour=$mode -q -o "$tmp/$mode.png"
done
oiiotool "$tmp/rgb.png" "$tmp/luv.png" --mosaic 2x1 -o "$out/colour-rgb-vs-luv.png"
# docs/colour.md: the ColorChecker under illuminant A rendered in rgb (left) and spectral (right).
for mode in rgb spectral; do
  "$voxray" render scenes/colour-checker-a.toml --width 300 --height 200 --set film.colour=$mode -q -o "$tmp/checker-$mode.png"
done
oiiotool "$tmp/checker-rgb.png" "$tmp/checker-spectral.png" --mosaic 2x1 -o "$out/colour-checker-a-rgb-vs-spectral.png"
rm -rf "$tmp"
if [ -d ../shared/data ]; then
  # The one-command look: the cranium CT as a DICOM series, rendered with no scene file, ray cast
  # (left) and path traced (right).
  look=$(mktemp -d)
  /usr/bin/python3 scripts/nrrd-to-dicom.py ../shared/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr \
    "$look/cranium-dicom" --flip-y >/dev/null
  "$voxray" render "$look/cranium-dicom" --width 480 --height 360 -q -o "$look/dvr.png"
  "$voxray" render "$look/cranium-dicom" --mode path --width 480 --height 360 -q -o "$look/path.png"
  oiiotool "$look/dvr.png" "$look/path.png" --mosaic 2x1 -o "$out/look-dicom.png"
  rm -rf "$look"
  # The photoreal still of the first screen: the print beside its CT (256 spp).
  "$voxray" render scenes/cranium-print.toml -q -o "$out/path-still.png"
  "$voxray" render scenes/ct-head.toml --width 480 --height 480 --spp 4 -q -o "$out/ct-head.png"
  "$voxray" render scenes/cranium-hybrid.toml --width 480 --height 480 --spp 4 -q -o "$out/cranium-hybrid.png"
  # A compare report on the real pair: its oblique deviation render and a screenshot of the page.
  report=$(mktemp -d)
  "$voxray" compare ../shared/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr \
    ../shared/data/meshes/invesalius_cranium_bone_hu226.stl.gz --iso 226 --mesh-scale 1,-1,1 -q -o "$report" || true
  cp "$report/deviation_oblique.png" "$out/compare-deviation.png"
  bash scripts/check-report-in-browser.sh "$report/report.html" "$report/shot.png" >/dev/null
  oiiotool "$report/shot.png" --cut 1200x1300+0+0 --resize 600x650 -o "$out/compare-report.png"
  rm -rf "$report"
fi
echo "wrote $(ls "$out" | wc -l) images to $out"
