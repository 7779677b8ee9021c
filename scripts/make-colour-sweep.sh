#!/usr/bin/env bash
# The ColorChecker under illuminant A as `voxray sweep` charts (docs/colour.md): time against
# mean CIEDE2000 for each colour mode, and for the spectral mode's bin count, both against a
# spectral render with 81 bins (5 nm), which lies 0.02 dE2000 from the closed form
# (docs/colour-checker.md).
# usage: scripts/make-colour-sweep.sh build/voxray
set -euo pipefail
voxray=${1:?usage: make-colour-sweep.sh path/to/voxray}
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene=scenes/colour-checker-a.toml
"$voxray" render "$scene" --set film.spectral.wavelengths=81 -q -o "$tmp/reference.exr"
"$voxray" sweep "$scene" --reference "$tmp/reference.exr" --vary 'film.colour="rgb","xyz","luv","spectral"' \
  --repeats 5 -q -o "$tmp/modes"
"$voxray" sweep "$scene" --reference "$tmp/reference.exr" --set 'film.colour="spectral"' \
  --vary film.spectral.wavelengths=3,6,9,18,36 --repeats 5 -q -o "$tmp/bins"
mkdir -p docs/images
cp "$tmp/modes/pareto.svg" docs/images/colour-checker-sweep-modes.svg
cp "$tmp/bins/pareto.svg" docs/images/colour-checker-sweep-bins.svg
cp "$tmp/modes/results.csv" docs/colour-checker-sweep-modes.csv
cp "$tmp/bins/results.csv" docs/colour-checker-sweep-bins.csv
echo "wrote docs/images/colour-checker-sweep-{modes,bins}.svg and docs/colour-checker-sweep-{modes,bins}.csv"
