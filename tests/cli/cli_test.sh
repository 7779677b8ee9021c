#!/usr/bin/env bash
# End-to-end checks of the voxray binary as a user runs it: help, version, the default render,
# error exits with file:line:col, --json, and Ctrl-C keeping a .partial image.
#   tests/cli/cli_test.sh VOXRAY_BINARY
set -uo pipefail
voxray=$1
repo=$(cd "$(dirname "$0")/../.." && pwd)  # before the cd below: $0 may be relative
source "$(dirname "$0")/check_lib.sh"
cd "$work"

check "--version prints the version" bash -c "'$voxray' --version | grep -q '^voxray [0-9]'"
check "--help lists the subcommands" bash -c "'$voxray' --help | grep -q render && '$voxray' --help | grep -q info"
check "render --help documents --set" bash -c "'$voxray' render --help | grep -q -- '--set'"
check "render with no arguments writes voxray.png" bash -c "'$voxray' render -q --width 64 --height 48 && test -s voxray.png"
check "the PNG is a 64x48 image" bash -c "python3 - <<'PY'
import struct
d = open('voxray.png', 'rb').read(32)
assert d[:8] == b'\x89PNG\r\n\x1a\n', d[:8]
w, h = struct.unpack('>II', d[16:24])
assert (w, h) == (64, 48), (w, h)
PY"
check "EXR output" bash -c "'$voxray' render -q --width 32 --height 24 -o out.exr && test -s out.exr"
check "film.working_space = acescg: the EXR carries AP1 chromaticities and the ACES white" bash -c "'$voxray' render -q --width 32 --height 24 --set 'film.working_space=\"acescg\"' -o aces.exr &&
  iinfo -v aces.exr | grep -q 'chromaticities: 0.713, 0.293, 0.165, 0.83, 0.128, 0.044, 0.32168, 0.33767'"
check "film.working_space = acescg: the PNG goes through OCIO from ACEScg" bash -c "'$voxray' render -q --width 32 --height 24 --set 'film.working_space=\"acescg\"' -o aces.png && test -s aces.png"
check "--json prints the phases" bash -c "'$voxray' render --width 32 --height 24 -o j.png --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j[\"complete\"] and j[\"rays\"] == 32 * 24, j
assert set(j[\"seconds\"]) == {\"parse\", \"load\", \"build\", \"render\", \"write\"}, j
assert j[\"memory_mib\"][\"peak\"] > 0
'"
printf '[film]\nwidht = 3\n' > bad.toml
check "a bad scene exits 1 with file:line:col and a suggestion" bash -c "
  ! '$voxray' render bad.toml -o bad.png 2> err.txt && grep -q 'bad.toml:2:1: .*did you mean .width.' err.txt && test ! -e bad.png"
check "an unknown --set key is an error" bash -c "
  ! '$voxray' render --set film.hieght=3 -o x.png 2> err.txt && grep -q \"did you mean 'height'\" err.txt && test ! -e x.png"
check "an unsupported output type is refused before rendering" bash -c "
  ! '$voxray' render -o out.bmp 2> err.txt && grep -q 'use one of .png' err.txt && test ! -e out.bmp"
"$voxray" make-phantom sphere --dims 40 --type u16 -q -o sphere.nrrd
check "make-phantom writes a NRRD that info reads" bash -c "'$voxray' info sphere.nrrd --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j[\"dims\"] == [40, 40, 40] and j[\"type\"] == \"u16\", j
'"
check "--max-memory refuses a volume larger than the cap, naming the file" bash -c "
  ! '$voxray' info sphere.nrrd --max-memory 0.0000001 2> err.txt && grep -q 'sphere.nrrd' err.txt"
printf '[[volume]]\nfile = "sphere.nrrd"\n' > sphere.toml
check "a scene renders a volume file relative to itself" bash -c "mkdir -p sub && cp sphere.toml sub/ && cp sphere.nrrd sub/ && '$voxray' render sub/sphere.toml -q --width 32 --height 32 -o s.png && test -s s.png"
printf '[film]\nwidth = 32\nheight = 32\n[[volume]]\nphantom = { kind = "sphere", dims = 24 }\n' > tiny.toml
check "sweep writes results.csv, results.json and pareto.svg" bash -c "
  '$voxray' sweep tiny.toml --vary volume.step=0.5,1 --vary volume.gradient=central,sobel --repeats 1 -o sw -q &&
  test \$(wc -l < sw/results.csv) -eq 5 && head -1 sw/results.csv | grep -q '^settings,seconds,rmse' &&
  python3 -c 'import json; r = json.load(open(\"sw/results.json\")); assert len(r[\"points\"]) == 4, r' &&
  grep -q '<svg' sw/pareto.svg"
check "sweep against a given reference EXR" bash -c "
  '$voxray' render tiny.toml -q -o ref.exr && '$voxray' sweep tiny.toml --vary volume.step=0.25,2 --repeats 1 --reference ref.exr -o sw2 -q &&
  test \$(wc -l < sw2/results.csv) -eq 3"
echo keep > keep.png
check "a failed render leaves an existing output untouched" bash -c "! '$voxray' render bad.toml -o keep.png 2>/dev/null; grep -q keep keep.png"
# Ctrl-C: a large render is interrupted; what was rendered is saved as .partial, nothing else.
# A tiny volume (loads at once, even under ASan) in a huge image (renders for long).
printf '[film]\nwidth = 3000\nheight = 3000\nspp = 16\n[[volume]]\nphantom = { kind = "sphere", dims = 24 }\n' > slow.toml
check "Ctrl-C saves a .partial image and exits 130" bash -c "
  '$voxray' render slow.toml -q -o big.png & pid=\$!
  sleep 3; kill -INT \$pid; wait \$pid; rc=\$?
  test \$rc -eq 130 && test -s big.partial.png && test ! -e big.png"

# voxray post and [[post]] (seed 002 post-render enhancement).
check "post filters a rendered EXR into a PNG" bash -c "
  '$voxray' render tiny.toml -q -o post-in.exr && '$voxray' post post-in.exr -o post-edges.png --filter edges --size 5 --json |
  python3 -c 'import json, sys; j = json.load(sys.stdin); assert j[\"filter\"] == \"edges\" and j[\"size\"] == 5 and j[\"space\"] == \"display\", j' &&
  test -s post-edges.png"
check "post: a bad filter name exits non-zero with a did-you-mean and writes nothing" bash -c "
  ! '$voxray' post post-in.exr -o post-bad.png --filter edgse 2> err.txt && grep -q \"did you mean 'edges'\" err.txt && test ! -e post-bad.png"
check "post: a key of another filter is refused" bash -c "
  ! '$voxray' post post-in.exr -o post-bad.png --filter median --amount 2 2> err.txt && grep -q \"unknown key 'amount'\" err.txt"
printf '[film]\nwidth = 32\nheight = 32\n[[volume]]\nphantom = { kind = "sphere", dims = 24 }\n[[post]]\nfilter = "emboss"\nsize = 7\n' > post.toml
check "a scene's [[post]] steps render" bash -c "'$voxray' render post.toml -q -o post.png && test -s post.png"
printf '[[volume]]\nphantom = { kind = "sphere", dims = 24 }\n[[post]]\nfilter = "smooth"\nsise = 5\n' > post-bad.toml
check "a bad [[post]] key cites file:line:col with a suggestion" bash -c "
  ! '$voxray' render post-bad.toml -o x.png 2> err.txt && grep -q \"post-bad.toml:5:1: .*did you mean 'size'\" err.txt"
# The path tracer's denoiser features and the denoiser (docs/denoising.md).
check "a path-traced EXR carries albedo.*, normal.* and variance.* for denoisers" bash -c "
  '$voxray' render -q --mode path --width 32 --height 24 --spp 8 -o dn-in.exr &&
  iinfo -v dn-in.exr > dn-info.txt && grep -q 'albedo.R (float), albedo.G (float), albedo.B (float)' dn-info.txt &&
  grep -q 'normal.X (float), normal.Y (float), normal.Z (float)' dn-info.txt &&
  grep -q 'variance.R (float), variance.G (float), variance.B (float)' dn-info.txt"
check "post --filter denoise reads the features from the EXR" bash -c "
  '$voxray' post dn-in.exr -o dn-out.exr --filter denoise --iterations 3 --json | grep -q '\"iterations\": 3' && test -s dn-out.exr"
check "post --filter denoise on an EXR without features is a clear error" bash -c "
  ! '$voxray' post post-in.exr -o dn-bad.exr --filter denoise 2> err.txt && grep -q 'has no albedo.R/G/B channels' err.txt && test ! -e dn-bad.exr"
printf '[film]\nwidth = 32\nheight = 24\nspp = 8\n[render]\nmode = \"path\"\n[[volume]]\nphantom = { kind = \"sphere\", dims = 24 }\n[[post]]\nfilter = \"denoise\"\n' > dn.toml
check "a path scene's [[post]] denoise renders to PNG" bash -c "'$voxray' render dn.toml -q -o dn.png && test -s dn.png"
check "[[post]] denoise in a ray-cast scene is refused before rendering" bash -c "
  ! '$voxray' render dn.toml --set 'render.mode=\"dvr\"' -q -o dn-rc.png 2> err.txt && grep -q 'needs the path tracer' err.txt && test ! -e dn-rc.png"

# Relevance-adaptive opacity (seed 000): its keys are sweepable.
adaptive_scene="$repo/scenes/adaptive-dvr.toml"
check "sweep varies render.relevance keys of the adaptive-dvr scene" bash -c "
  '$voxray' sweep '$adaptive_scene' --vary render.relevance.function=binary,gradient --vary render.relevance.t_max=0.05,0.2 \\
    --set film.width=24 --set film.height=24 --repeats 1 -o sw-adaptive -q &&
  test \$(wc -l < sw-adaptive/results.csv) -eq 5 && grep -q 'render.relevance.function=gradient' sw-adaptive/results.csv"

# Two-level volume rendering (seed 001): the global mode is sweepable.
focus_scene="$repo/scenes/focus-context.toml"
check "sweep varies render.two_level.global of the focus-context scene" bash -c "
  '$voxray' sweep '$focus_scene' --vary render.two_level.global=dvr,mip \\
    --set film.width=24 --set film.height=24 --repeats 1 -o sw-two-level -q &&
  test \$(wc -l < sw-two-level/results.csv) -eq 3 && grep -q 'render.two_level.global=mip' sw-two-level/results.csv"

# Multifield classification (seed 004): --stats and --json report each field; the colour
# field's reconstruction is sweepable.
multifield_scene="$repo/scenes/multifield.toml"
check "render --stats reports the multifield scene's field with its memory" bash -c "
  '$voxray' render '$multifield_scene' --width 32 --height 24 --stats -q -o mf.png 2> stats.txt &&
  grep -q '^field    temperature: phantom, 56x56x56 f32, 0.7 MiB, loaded in' stats.txt"
check "render --json lists the fields with their MiB and state" bash -c "
  '$voxray' render '$multifield_scene' --width 32 --height 24 --json -o mf.png > mf.json &&
  python3 -c 'import json,sys; f=json.load(open(\"mf.json\"))[\"fields\"][0]; sys.exit(not (f[\"name\"]==\"temperature\" and f[\"state\"]==\"loaded\" and abs(f[\"mib\"]-0.67)<0.01))'"
check "sweep varies the colour field's reconstruction" bash -c "
  '$voxray' sweep '$multifield_scene' --vary field.reconstruction=nearest,trilinear \\
    --set film.width=24 --set film.height=24 --set film.spp=1 --repeats 1 -o sw-multifield -q &&
  test \$(wc -l < sw-multifield/results.csv) -eq 3 && grep -q 'field.reconstruction=nearest' sw-multifield/results.csv"

# The path tracer (issue 14): a render, its --stats and --json figures, a float EXR, and a sweep
# of its sample count against a path-traced reference (RMSE falls with the samples).
printf '[film]\nwidth = 24\nheight = 24\n[render]\nmode = "path"\n[[volume]]\nphantom = { kind = "sphere", dims = 24 }\n[[light]]\ntype = "environment"\nintensity = 0.5\n[[light]]\ntype = "directional"\ndirection = [0, 1, -1]\nintensity = 3\n' > path.toml
check "render mode = path writes an image and reports paths in --stats" bash -c "
  '$voxray' render path.toml --spp 4 --stats -q -o path.png 2> stats.txt && test -s path.png &&
  grep -q '^paths    2304 (' stats.txt && grep -q '0 above their majorant' stats.txt && grep -q '^         majorant grid' stats.txt"
check "render mode = path --json has the path figures" bash -c "
  '$voxray' render path.toml --spp 2 --json -o path-j.png > path.json &&
  python3 -c 'import json,sys; j=json.load(open(\"path.json\")); p=j[\"path\"]; sys.exit(not (j[\"integrator\"]==\"path\" and p[\"paths\"]==1152 and p[\"majorant_violations\"]==0 and p[\"scatter_events\"]>0))'"
check "a path-traced EXR is float" bash -c "
  '$voxray' render path.toml --spp 2 -q -o path.exr && oiiotool --info -v path.exr | grep -q 'R (float), G (float), B (float), A (float)'"
check "sweep the path tracer's spp against its own reference: RMSE falls" bash -c "
  '$voxray' sweep path.toml --vary film.spp=1,16,256 --reference-spp 256 --repeats 1 -o sw-path -q &&
  python3 -c '
import csv
rows = list(csv.DictReader(open(\"sw-path/results.csv\")))
e = {r[\"settings\"]: float(r[\"rmse\"]) for r in rows}
assert e[\"film.spp=16\"] < 0.5 * e[\"film.spp=1\"], e
# independent of the reference (its own seed): at its spp the error is sqrt(2) x its noise
# (0.34 x the 16-spp error), not 0 as a render sharing its samples would be
assert e[\"film.spp=256\"] > 0.2 * e[\"film.spp=16\"], e
'"
check "render mode = path with an unreadable environment map exits 1 naming file:line:col" bash -c "
  printf '[render]\nmode = \"path\"\n[[volume]]\nphantom = { kind = \"sphere\", dims = 8 }\n[[light]]\ntype = \"environment\"\nfile = \"sky.exr\"\n' > badsky.toml &&
  echo 'not an image' > sky.exr && ! '$voxray' render badsky.toml -o badsky.png 2> err.txt && grep -q 'badsky.toml:7:8: ' err.txt && test ! -e badsky.png"

# A one-command look at any scan or mesh (issue 16): no scene file.
"$voxray" make-phantom sphere --dims 48 --type u16 --radius 15 --material 1000 -q -o look.nrrd
check "render VOLUME draws it with an automatic scene" bash -c "
  '$voxray' render look.nrrd --width 64 --height 48 -q -o look.png && test -s look.png"
check "voxray scene VOLUME writes that scene, and rendering it gives the same image" bash -c "
  '$voxray' scene look.nrrd -q -o scenes-out/look.toml && grep -q 'Two peaks: one surface at ISO-50' scenes-out/look.toml &&
  '$voxray' render scenes-out/look.toml --width 64 --height 48 -q -o look-from-scene.png && cmp -s look.png look-from-scene.png"
check "render VOLUME --save-scene keeps what was rendered" bash -c "
  '$voxray' render look.nrrd --width 32 --height 32 -q -o l.png --save-scene kept/look.toml && test -s kept/look.toml &&
  cd kept && '$voxray' render look.toml --width 32 --height 32 -q -o ../l2.png && cmp -s ../l.png ../l2.png"
check "render MESH draws it" bash -c "
  '$voxray' mesh look.nrrd --iso 500 -q -o look.stl && '$voxray' render look.stl --width 48 --height 48 -q -o mesh.png && test -s mesh.png"
check "render of a file voxray does not read names what it reads" bash -c "
  printf '\\001\\002binary' > scan.dat; '$voxray' render scan.dat -o x.png 2> err.txt; test \$? -eq 1 &&
  grep -q 'volumes .nrrd .nhdr' err.txt && grep -q 'meshes .stl' err.txt"
check "render VOLUME --mode path path-traces the automatic scene, and voxray scene --path writes it" bash -c "
  '$voxray' render look.nrrd --mode path --spp 4 --width 32 --height 32 -q -o p.png --save-scene kept/look-path.toml &&
  grep -q 'mode = \"path\"' kept/look-path.toml && grep -q '\[volume.medium\]' kept/look-path.toml &&
  '$voxray' scene look.nrrd --path -q -o scenes-out/look-path.toml && grep -q 'spp = 64' scenes-out/look-path.toml"
check "render MESH --mode path" bash -c "
  '$voxray' render look.stl --mode path --spp 2 --width 32 --height 32 -q -o mp.png && test -s mp.png"
check "--mode on a scene file overrides render.mode; an unknown mode names the known ones" bash -c "
  '$voxray' render scenes-out/look.toml --mode mip --width 32 --height 32 -q -o mip.png && test -s mip.png &&
  ! '$voxray' render scenes-out/look.toml --mode fancy -o f.png 2> err.txt && grep -q 'isosurface' err.txt"
check "--noise stops the path tracer at the estimated error; --json reports the passes" bash -c "
  '$voxray' render '$repo/tests/data/path/heterogeneous.toml' --noise 0.05 --json -o n.png > n.json &&
  grep -q '\"stopped_by\": \"noise\"' n.json && grep -q '\"error_estimate\"' n.json"
check "--adaptive needs --noise; with it the passes trace ever fewer pixels" bash -c "
  ! '$voxray' render '$repo/tests/data/path/heterogeneous.toml' --adaptive -o a.png 2> err.txt && grep -q 'give --noise' err.txt &&
  '$voxray' render '$repo/tests/data/path/heterogeneous.toml' --adaptive --noise 0.1 --json -o a.png > a.json &&
  python3 -c \"import json; p = json.load(open('a.json'))['progressive']['passes']; assert p[-1]['active'] < p[0]['active'], p[-1]\""
check "--time on a ray-cast scene is refused with the reason" bash -c "
  ! '$voxray' render scenes-out/look.toml --time 1 -o t.png 2> err.txt && grep -q 'path tracer' err.txt"
check "--save-scene on a scene file is refused" bash -c "
  '$voxray' render scenes-out/look.toml --save-scene y.toml -o y.png 2> err.txt; test \$? -eq 1 && grep -q 'is a scene already' err.txt"

finish_checks "cli"
