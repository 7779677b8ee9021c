#!/usr/bin/env bash
# Distributed renders under mpirun (docs/distributed.md), on this one machine: the images of
# `mpirun -np 1`, `-np 2`, `-np 3` and of the plain binary are equal in every bit (idiff -fail 0,
# every channel of every part) for the ray caster, the path tracer and adaptive sampling; a sweep's
# figures equal one process's, its combinations shared by ranks or its frames by tiles; a rank
# killed mid-render ends the job non-zero, mpirun names it, and rank 0 saves the render so far,
# which --resume continues to the same bits as one run; Ctrl-C on mpirun does the same.
#   tests/cli/mpi_cli_test.sh VOXRAY_BINARY SOURCE_DIR
set -uo pipefail
voxray=$1
src=$2
source "$(dirname "$0")/check_lib.sh"
cd "$work"
# As root mpirun wants --allow-run-as-root; more ranks than cores want --oversubscribe; each
# rank's threads want --bind-to none (mpirun binds a rank to one core by default).
mpi_flags=(--allow-run-as-root --oversubscribe --bind-to none)
mpi() { local n=$1; shift; mpirun "${mpi_flags[@]}" -np "$n" "$@"; }
same() { idiff -q -a -fail 0 -failpercent 0 "$1" "$2"; }
attr() { iinfo -v -a "$1" | sed -n "s/^ *$2: \"\\(.*\\)\"/\\1/p" | head -1; }
until_file() { for _ in $(seq 1 1200); do [ -s "$1" ] && return 0; sleep 0.1; done; return 1; }
# The pid of rank $2 among the children of mpirun $1 (Open MPI puts the rank in the environment).
rank_pid() {
  for p in $(pgrep -P "$1"); do
    tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2" && { echo "$p"; return 0; }
  done
  return 1
}
path=$src/tests/data/path/heterogeneous.toml
small=(--set film.width=48 --set film.height=40 --threads 1 -q)

# Commands other than render run on rank 0 alone (N copies would write the same files).
mpi 2 "$voxray" make-phantom sphere -o sphere.nrrd > phantom.out 2> phantom.err
check "make-phantom under mpirun -np 2 succeeds and writes once" test $? -eq 0 -a -s sphere.nrrd
check "it says it runs on rank 0 alone" grep -q "make-phantom runs on rank 0 alone" phantom.err
check "and only once" test "$(grep -c 'wrote sphere.nrrd' phantom.err)" -eq 1

# The ray caster: the default scene, one pass of tiles.
check "ray caster, one process" "$voxray" render --width 96 --height 72 --threads 1 -q -o rc.exr
for n in 1 2 3; do
  check "ray caster, mpirun -np $n" mpi $n "$voxray" render --width 96 --height 72 --threads 1 -q -o rc$n.exr
  check "ray caster: -np $n equals one process, bit for bit" same rc.exr rc$n.exr
done
# The path tracer: passes of pixel blocks; then adaptive sampling, whose pixels stop by the
# sums every rank must agree on.
check "path tracer, one process" "$voxray" render "$path" "${small[@]}" --spp 24 -o p.exr
for n in 1 2 3; do
  check "path tracer, mpirun -np $n" mpi $n "$voxray" render "$path" "${small[@]}" --spp 24 -o p$n.exr
  check "path tracer: -np $n equals one process, bit for bit" same p.exr p$n.exr
done
check "adaptive, one process" "$voxray" render "$path" "${small[@]}" --spp 96 --noise 0.1 --adaptive -o a.exr
check "adaptive, mpirun -np 3" mpi 3 "$voxray" render "$path" "${small[@]}" --spp 96 --noise 0.1 --adaptive -o a3.exr
check "adaptive: -np 3 equals one process, bit for bit" same a.exr a3.exr

# Sweeps: with at least as many combinations as ranks each combination is rendered by one rank
# (handed out by rank 0), with fewer each frame is shared by tiles; either way the reference is
# shared by tiles, and every figure but the seconds equals one process's, to the last digit.
same_figures() {  # same_figures DIR_A DIR_B N: N points in each, equal but for their seconds
  python3 -c '
import json, sys
def figures(d):
    return [(p["settings"], p["rmse"], p["max_abs"], p["mean_de2000"]) for p in json.load(open(d + "/results.json"))["points"]]
a, b = figures(sys.argv[1]), figures(sys.argv[2])
assert len(a) == int(sys.argv[3]), f"{len(a)} points, {sys.argv[3]} expected"
assert a == b, f"{a} != {b}"' "$@"; }
sweep=(sweep "$path" --set film.width=48 --set film.height=40 --threads 1 --repeats 1)
check "sweep of 6 combinations, one process" "$voxray" "${sweep[@]}" --reference-spp 64 --vary film.spp=4,8,16 --vary volume.step=0.5,1 -q -o sw1
check "sweep of 6 combinations, mpirun -np 3" bash -c "mpirun ${mpi_flags[*]} -np 3 '$voxray' ${sweep[*]} --reference-spp 64 --vary film.spp=4,8,16 --vary volume.step=0.5,1 -o sw3 2> sw3.err"
check "the 6 combinations' figures equal one process's" same_figures sw1 sw3 6
check "each combination was reported once, with the rank that rendered it" test "$(grep -c '^sweep: [1-6]/6 .* (rank [0-2])$' sw3.err)" -eq 6
check "ranks other than 0 rendered combinations" grep -q '^sweep: .* (rank [12])$' sw3.err
check "rank 0 alone wrote the results" test "$(grep -c 'wrote sw3/' sw3.err)" -eq 1
check "sweep of 2 combinations, one process" "$voxray" "${sweep[@]}" --reference-spp 64 --vary film.spp=4,16 -q -o sw1b
check "sweep of 2 combinations over 3 ranks (frames shared by tiles)" mpi 3 "$voxray" "${sweep[@]}" --reference-spp 64 --vary film.spp=4,16 -q -o sw3b
check "the 2 combinations' figures equal one process's" same_figures sw1b sw3b 2
check "sweep against a reference EXR, mpirun -np 2" bash -c "
  mpirun ${mpi_flags[*]} -np 2 '$voxray' ${sweep[*]} --vary film.spp=4,8 --reference p.exr -q -o sw2r &&
  '$voxray' ${sweep[*]} --vary film.spp=4,8 --reference p.exr -q -o sw1r"
check "its figures equal one process's" same_figures sw1r sw2r 2

# A rank killed mid-render (SIGKILL, once checkpoints show whole passes).
# mpirun kills what is left a second after stopping the job; a loaded machine (CI) may need more
# for rank 0 to save, as a large image would (docs/distributed.md).
grace=(--mca odls_base_sigkill_timeout 20)
mpirun "${mpi_flags[@]}" "${grace[@]}" -np 3 "$voxray" render "$path" "${small[@]}" --spp 65536 --checkpoint 0.2 -o kill.exr > kill.out 2> kill.err &
job=$!
check "checkpoints appear while the job renders" until_file kill.partial.exr
victim=$(rank_pid $job 1)
check "rank 1 found among mpirun's children" test -n "$victim"
[ -n "$victim" ] && kill -KILL "$victim"
wait $job
rc=$?
check "the job exits non-zero when a rank dies (exit $rc)" test $rc -ne 0
check "mpirun names the rank that died" grep -q "rank 1 .*exited on signal 9" kill.err
# Rank 0 usually outlives the dead rank and saves the render itself; now and then (1 kill in 12
# here) Open MPI ends rank 0 too, inside a transfer from the rank that died, and the last
# checkpoint is what is saved. Either way the saved render must be there and continue.
grep -q "voxray: the MPI job of 3 ranks was stopped" kill.err || echo "mpi_cli: note: Open MPI ended rank 0 too; the checkpoint is the saved state"
check "rank 0 saved the render so far" test -s kill.partial.exr
c=$(attr kill.partial.exr voxray:spp)
check "the saved render ($c spp) continues, in one process, to $((c + 8)) spp equal to one run" bash -c "
  '$voxray' render '$path' ${small[*]} --resume kill.partial.exr --spp $((c + 8)) -o kill.exr &&
  '$voxray' render '$path' ${small[*]} --spp $((c + 8)) -o kill-one.exr && idiff -q -a -fail 0 -failpercent 0 kill-one.exr kill.exr"

# Ctrl-C on mpirun: it stops every rank with SIGTERM, and rank 0 saves as one process does.
mpirun "${mpi_flags[@]}" "${grace[@]}" -np 2 "$voxray" render "$path" "${small[@]}" --spp 65536 --checkpoint 0.2 -o int.exr > int.out 2> int.err &
job=$!
check "checkpoints appear while the job renders" until_file int.partial.exr
kill -INT $job
wait $job
rc=$?
check "Ctrl-C on mpirun exits non-zero (exit $rc)" test $rc -ne 0
check "rank 0 says where the interrupted render is" grep -q "voxray: interrupted after .* whole passes" int.err
c=$(attr int.partial.exr voxray:spp)
check "the interrupted render ($c spp) continues under mpirun -np 2 to $((c + 8)) spp equal to one run" bash -c "
  mpirun ${mpi_flags[*]} -np 2 '$voxray' render '$path' ${small[*]} --resume int.partial.exr --spp $((c + 8)) -o int.exr &&
  '$voxray' render '$path' ${small[*]} --spp $((c + 8)) -o int-one.exr && idiff -q -a -fail 0 -failpercent 0 int-one.exr int.exr"
# Every rank reads the volume itself: two ranks on this machine may take half of its memory each.
# A (sparse) volume of 1 GiB more than half is refused before anything is allocated, with
# --max-memory far above it; one process renders it.
half=$(awk '/^MemTotal:/ { printf "%.0f", $2 * 1024 / 2 }' /proc/meminfo)
slices=$(( (half + (1 << 30)) / (4096 * 4096) + 1 ))
printf 'NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4096 4096 %d\nencoding: raw\ndata file: big.raw\n' $slices > big.nhdr
truncate -s $((4096 * 4096 * slices)) big.raw
mpi 2 "$voxray" render big.nhdr --max-memory 100000 -q -o big.png > big.out 2> big.err
rc=$?
check "a volume over a rank's share of the memory is refused (exit $rc)" test $rc -ne 0
check "the refusal says it is each rank's share" grep -q "the cap of each of the 2 ranks on this machine" big.err
check "and no image is written" test ! -e big.png
printf '[[volume]]\nfile = "big.nhdr"\n' > big.toml
mpi 2 "$voxray" sweep big.toml --vary film.spp=1,2 --max-memory 100000 -q -o big-sweep > big.out 2> big-sweep.err
rc=$?
check "a sweep of it is refused too (exit $rc), saying it is each rank's share" bash -c "
  test $rc -ne 0 && grep -q 'the cap of each of the 2 ranks on this machine' big-sweep.err"
check "and writes no results" test ! -e big-sweep/results.csv
rm -f big.raw
finish_checks mpi_cli
