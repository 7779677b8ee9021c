#!/usr/bin/env bash
# End-to-end checks of the path tracer's interrupt, resume and checkpoints through the CLI: a
# render continued with --resume equals one run to the same samples in every bit (idiff -fail 0,
# every channel of every part); Ctrl-C (SIGINT) exits 130 and saves the image so far with its
# state (an EXR, beside a display image); a state from another scene, a truncated or foreign
# EXR, and a ray-cast scene are refused with exit 1 and the file is left as it was; --checkpoint
# saves the state while rendering and a render killed outright resumes from the last one.
#   tests/cli/resume_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
src=$2
source "$(dirname "$0")/check_lib.sh"
cd "$work"
scene=$src/tests/data/path/heterogeneous.toml
same() { idiff -q -a -fail 0 -failpercent 0 "$1" "$2"; }
attr() { iinfo -v -a "$1" | sed -n "s/^ *$2: \"\\(.*\\)\"/\\1/p" | head -1; }
# Signals are sent on events, not after fixed sleeps (a loaded machine or a sanitizer build can
# take seconds to start): until_caught waits until process $1 has its SIGINT handler (Linux
# /proc SigCgt, bit 2) -- a background job starts with SIGINT ignored, so an earlier Ctrl-C
# would be lost -- and until_file until file $1 exists (a checkpoint: whole passes done).
until_caught() {
  for _ in $(seq 1 600); do
    local mask
    mask=$(sed -n 's/^SigCgt:\t*//p' "/proc/$1/status" 2>/dev/null) || return 1
    [ -n "$mask" ] && (( (16#$mask >> 1) & 1 )) && return 0
    sleep 0.1
  done
  return 1
}
until_file() { for _ in $(seq 1 1200); do [ -s "$1" ] && return 0; sleep 0.1; done; return 1; }

check "one run to 48 spp" "$voxray" render "$scene" --spp 48 -o one.exr -q
check "16 spp, continued to 48" bash -c "'$voxray' render '$scene' --spp 16 -o part.exr -q &&
  '$voxray' render '$scene' --resume part.exr --spp 48 -o cont.exr -q"
check "continued equals one run, bit for bit" same one.exr cont.exr
check "the EXR header says 48 spp, complete" bash -c "[ \"\$(iinfo -v -a cont.exr | grep -c 'voxray:spp: \"48\"')\" -ge 1 ] && ! iinfo -v -a cont.exr | grep 'voxray:spp:' | grep -vq '\"48\"' && iinfo -v -a cont.exr | grep -q 'voxray:complete: \"yes\"'"
check "without -o it continues into the file it resumes" bash -c "cp part.exr self.exr &&
  '$voxray' render '$scene' --resume self.exr --spp 48 -q && idiff -q -a -fail 0 -failpercent 0 one.exr self.exr"

# Ctrl-C: a long render (64x64, up to 65536 spp) interrupted once a checkpoint shows whole passes.
"$voxray" render "$scene" --set film.width=64 --set film.height=64 --spp 65536 --checkpoint 0.2 -o big.exr -q &
pid=$!
until_caught $pid && until_file big.partial.exr
sleep 0.3
kill -INT $pid
wait $pid
rc=$?
check "SIGINT exits 130" test "$rc" = 130
check "the interrupted render is saved as big.partial.exr, incomplete" bash -c "test -s big.partial.exr && test ! -e big.exr &&
  iinfo -v -a big.partial.exr | grep -q 'voxray:complete: \"no'"
k=$(attr big.partial.exr voxray:spp)
check "it holds whole passes ($k spp)" bash -c "[ -n '$k' ] && [ '$k' -gt 0 ] && [ \$(( $k % 4 )) = 0 ]"
n=$((k + 8))
check "resumed to $n spp equals one run to $n" bash -c "
  '$voxray' render '$scene' --set film.width=64 --set film.height=64 --resume big.partial.exr --spp $n -o big-cont.exr -q &&
  '$voxray' render '$scene' --set film.width=64 --set film.height=64 --spp $n -o big-one.exr -q && idiff -q -a -fail 0 -failpercent 0 big-one.exr big-cont.exr"

# A display image: the state goes beside it.
"$voxray" render "$scene" --set film.width=64 --set film.height=64 --spp 65536 --checkpoint 0.2 -o shot.png -q &
pid=$!
until_caught $pid && until_file shot.partial.exr
sleep 0.3
kill -INT $pid
wait $pid
check "a PNG render interrupted: shot.partial.png and its state shot.partial.exr" bash -c "test -s shot.partial.png && test -s shot.partial.exr"
check "the state continues into the PNG" "$voxray" render "$scene" --set film.width=64 --set film.height=64 --resume shot.partial.exr --spp $(( $(attr shot.partial.exr voxray:spp) + 4 )) -o shot.png -q

# Ctrl-C before the first pass ends (a 1024 x 1024 first pass takes seconds): the finished
# tiles are saved as an image alone, and nothing claims it can be continued. A Ctrl-C while
# the scene is still being built writes nothing; then again, a little later.
for delay in 0.5 1 2 4 8; do
  "$voxray" render "$scene" --set film.width=1024 --set film.height=1024 --spp 65536 -o early.exr 2> early.txt &
  pid=$!
  until_caught $pid
  sleep $delay
  kill -INT $pid
  wait $pid
  rc=$?
  grep -q 'before rendering' early.txt || break
done
check "SIGINT in the first pass exits 130" test "$rc" = 130
check "... saving early.partial.exr without a resume state, saying there is nothing to continue" bash -c "
  test -s early.partial.exr && ! iinfo -v early.partial.exr | grep -q 'oiio:subimages: 2' && grep -q 'nothing to continue' early.txt &&
  ! grep -q 'continue with' early.txt"

# Refusals leave the file as it was.
cp part.exr keep.exr
sum_before=$(md5sum keep.exr)
check "another scene: exit 1 naming what differs" bash -c "! '$voxray' render '$scene' --set camera.fov=31 --resume keep.exr --spp 48 -o keep.exr -q 2> err.txt &&
  grep -q 'another scene: \[camera\] differs' err.txt"
check "another size: exit 1" bash -c "! '$voxray' render '$scene' --width 16 --resume keep.exr --spp 48 -o keep.exr -q 2> err.txt && grep -q 'keep.exr' err.txt"
head -c 9000 part.exr > cut.exr
check "a truncated EXR: exit 1 naming it" bash -c "! '$voxray' render '$scene' --resume cut.exr --spp 48 -o cut.exr -q 2> err.txt && grep -q 'cut.exr' err.txt"
check "the truncated file is left as it was" test "$(stat -c %s cut.exr)" = 9000
"$voxray" render "$src/scenes/default.toml" --width 32 --height 24 --spp 1 -o plain.exr -q 2>/dev/null ||
  "$voxray" render --width 32 --height 24 --spp 1 -o plain.exr -q
check "a ray-cast EXR has no state: exit 1" bash -c "! '$voxray' render '$scene' --resume plain.exr --spp 48 -o x.exr -q 2> err.txt && grep -q 'no voxray resume state' err.txt"
check "--resume on a ray-cast scene: exit 1" bash -c "! '$voxray' render --width 32 --height 24 --resume part.exr -o y.exr -q 2> err.txt && grep -q 'path tracer' err.txt"
check "the refused files are untouched" test "$(md5sum keep.exr)" = "$sum_before"

# Checkpoints: killed outright (SIGKILL, nothing saved at the end) after checkpoints were written.
"$voxray" render "$scene" --set film.width=64 --set film.height=64 --spp 65536 --checkpoint 0.3 -o ck.exr -q &
pid=$!
until_file ck.partial.exr
sleep 0.5
kill -KILL $pid
wait $pid 2>/dev/null
check "--checkpoint left ck.partial.exr" test -s ck.partial.exr
c=$(attr ck.partial.exr voxray:spp)
check "the checkpoint ($c spp) resumes to $((c + 4)) equal to one run" bash -c "
  '$voxray' render '$scene' --set film.width=64 --set film.height=64 --resume ck.partial.exr --spp $((c + 4)) -o ck.exr -q &&
  '$voxray' render '$scene' --set film.width=64 --set film.height=64 --spp $((c + 4)) -o ck-one.exr -q && idiff -q -a -fail 0 -failpercent 0 ck-one.exr ck.exr"
check "a finished render removes the checkpoint it wrote" bash -c "
  '$voxray' render '$scene' --spp 400 --checkpoint 0.001 -o fin.exr -q && test -s fin.exr && test ! -e fin.partial.exr"
# Spectral paths (hero wavelengths) render in passes too: continued equals one run; bins cannot.
spectral="--set film.colour=\"spectral\""
check "spectral: 8 spp continued to 20 equals one run to 20, bit for bit" bash -c "
  '$voxray' render '$scene' $spectral --spp 8 -o sp-part.exr -q &&
  '$voxray' render '$scene' $spectral --resume sp-part.exr --spp 20 -o sp-cont.exr -q &&
  '$voxray' render '$scene' $spectral --spp 20 -o sp-one.exr -q && idiff -q -a -fail 0 -failpercent 0 sp-one.exr sp-cont.exr"
check "spectral: --noise 0.2 stops by the estimate" bash -c "
  '$voxray' render '$scene' $spectral --noise 0.2 --spp 4096 -o sp-noise.exr -q --json > sp.json &&
  grep -q '\"stopped_by\": *\"noise\"' sp.json"
check "an RGB state refused for the spectral scene, naming [film]" bash -c "! '$voxray' render '$scene' $spectral --resume part.exr --spp 48 -o z.exr -q 2> err.txt && grep -q 'film' err.txt"
check "spectral bins: --resume refused" bash -c "! '$voxray' render '$scene' $spectral --set film.spectral.sampling=\"bins\" --resume sp-part.exr --spp 48 -o z.exr -q 2> err.txt && grep -q 'wavelength bins' err.txt"
finish_checks resume_cli
