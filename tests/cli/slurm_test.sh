#!/bin/sh
# Slurm.FrameArray: a one-node Slurm on localhost (munged, slurmctld and slurmd from a generated
# slurm.conf, everything in a temporary folder, the daemons stopped at the end), an 8-frame
# turntable through examples/slurm/submit.sh (a 3-task array and its dependent finish step), and
# each frame compared byte for byte with the frame rendered alone by one process. Every wait has a
# deadline; the daemons are stopped by their pid files whatever happens.
#
# Slurm.TileMerge (MODE tiles): the same Slurm, a 16-tile still through examples/slurm/submit_tiles.sh
# (a 16-task array of celray render --tile I/16 and its dependent merge step), the merged PNG and
# passes compared byte for byte with the frame rendered by one process; then two tiles deleted
# and a second submission, whose merge step renders exactly those again.
#
#   slurm_test.sh CELRAY SOURCE_DIR [frames|tiles]
set -eu
CELRAY=$1
SOURCE=$2
MODE=${3:-frames}
D=$(mktemp -d "${TMPDIR:-/tmp}/celray-slurm.XXXXXX")
stop() {
    for pid in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munge/munged.pid"; do
        [ -s "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
    done
    sleep 1
    rm -rf "$D"
}
trap stop EXIT
fail() {
    echo "Slurm ($MODE): $*" >&2
    for log in "$D"/slurmctld.log "$D"/slurmd.log "$D"/out/*.log; do
        [ -f "$log" ] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
    done
    exit 1
}
# Waits at most $1 seconds for the command in $2 to succeed.
await() {
    limit=$1
    shift
    waited=0
    until eval "$1"; do
        waited=$((waited + 1))
        [ "$waited" -le "$limit" ] || return 1
        sleep 1
    done
}

for tool in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$tool" >/dev/null || fail "$tool is not installed (the packages slurm-wlm and munge; setup.sh installs them)"
done

# munge: its own key, socket, pid, log and seed in the folder (--force: the folder is not the
# system's, which munged's ownership checks expect).
mkdir -p "$D/munge" "$D/state" "$D/spool" "$D/out"
chmod 700 "$D/munge"
dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$D/munge/munge.key"
munged --force --key-file="$D/munge/munge.key" --socket="$D/munge/munge.sock" --pid-file="$D/munge/munged.pid" \
    --log-file="$D/munge/munged.log" --seed-file="$D/munge/munged.seed" || fail "munged did not start"

# Ports from the process id, so two runs at once do not meet.
port=$((20000 + ($$ % 10000) * 2))
user=$(id -un)
cpus=$(nproc)
cat > "$D/slurm.conf" <<CONF
ClusterName=celraytest
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$D/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=celray Nodes=localhost Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF="$D/slurm.conf"
slurmctld -i || fail "slurmctld did not start"
slurmd -N localhost || fail "slurmd did not start"
await 60 '[ "$(sinfo -h -o %t 2>/dev/null)" = idle ]' || fail "the node did not come up idle within 60 s"

if [ "$MODE" = tiles ]; then
    # A 16-tile still through the example's own scripts, lines, samples and a wide filter included.
    out="$D/out/still.png"
    options="--size 96x72 --lines --line-width 4 --samples 3 --filter gaussian:3"
    ids=$(CELRAY="$CELRAY" CELRAY_AOV="$D/out/still.passes.exr" SUBMIT_ARGS="--cpus-per-task=1" \
        "$SOURCE/examples/slurm/submit_tiles.sh" "$SOURCE/scenes/sphere_point.json" "$out" 16 $options) || fail "submit_tiles.sh failed"
    merge=${ids#* }
    await 300 '[ -z "$(squeue -h 2>/dev/null)" ]' || fail "the jobs did not end within 300 s"
    grep -q "16 tiles merged" "$D/out/celray-$merge-merge.log" || fail "the merge step did not complete"
    [ "$(ls "$D"/out/still.tiles/tile.*.png | wc -l)" -eq 16 ] || fail "the array did not leave 16 tiles"
    "$CELRAY" render "$SOURCE/scenes/sphere_point.json" -o "$D/alone.png" --aov "$D/alone.exr" $options 2>/dev/null || fail "the frame alone failed"
    cmp -s "$D/alone.png" "$out" || fail "the merged tiles differ from the frame rendered alone"
    cmp -s "$D/alone.exr" "$D/out/still.passes.exr" || fail "the merged pass tiles differ from the passes rendered alone"
    # Two failed tasks: their tiles are gone; the second submission's merge step renders exactly those.
    rm "$D/out/still.tiles/tile.0004.png" "$D/out/still.tiles/tile.0011.passes.exr" "$out"
    ids=$(CELRAY="$CELRAY" CELRAY_AOV="$D/out/still.passes.exr" SUBMIT_ARGS="--cpus-per-task=1" \
        "$SOURCE/examples/slurm/submit_tiles.sh" "$SOURCE/scenes/sphere_point.json" "$out" 16 $options) || fail "the second submit_tiles.sh failed"
    await 300 '[ -z "$(squeue -h 2>/dev/null)" ]' || fail "the second jobs did not end within 300 s"
    cmp -s "$D/alone.png" "$out" || fail "the remerged tiles differ from the frame rendered alone"
    cmp -s "$D/alone.exr" "$D/out/still.passes.exr" || fail "the remerged passes differ from the passes rendered alone"
    echo "Slurm.TileMerge: 16 tiles through an array and a dependent merge, byte for byte the frame alone (PNG and passes); a rerun remerges"
    exit 0
fi

# The sequence through the example's own scripts: 8 frames, 3 a task.
out="$D/out/turn.####.png"
options="--turntable 8 --size 64x48 --lines --samples 2"
ids=$(CELRAY="$CELRAY" SUBMIT_ARGS="--cpus-per-task=1" "$SOURCE/examples/slurm/submit.sh" \
    "$SOURCE/scenes/sphere_point.json" "$out" 1 8 3 $options) || fail "submit.sh failed"
finish=${ids#* }
await 180 '[ -z "$(squeue -h 2>/dev/null)" ]' || fail "the jobs did not end within 180 s"
grep -q "frames 1 to 8 are complete" "$D/out/celray-$finish-finish.log" || fail "the finish step did not complete"
for k in 1 2 3 4 5 6 7 8; do
    grep -q "celray: frame $k of [0-9]*, [0-9.]* s -> $D/out/turn.000$k.png" "$D"/out/celray-*_*.log || fail "no task log line for frame $k"
    "$CELRAY" render "$SOURCE/scenes/sphere_point.json" -o "$D/alone.png" --frame "$k" $options 2>/dev/null || fail "frame $k alone failed"
    cmp -s "$D/alone.png" "$D/out/turn.000$k.png" || fail "frame $k from the array differs from frame $k rendered alone"
done

# A task that failed: its frames are gone; the finish step of a second submission renders only those.
rm "$D/out/turn.0004.png" "$D/out/turn.0005.png"
ids=$(CELRAY="$CELRAY" SUBMIT_ARGS="--cpus-per-task=1" "$SOURCE/examples/slurm/submit.sh" \
    "$SOURCE/scenes/sphere_point.json" "$out" 1 8 3 $options) || fail "the second submit.sh failed"
await 180 '[ -z "$(squeue -h 2>/dev/null)" ]' || fail "the second jobs did not end within 180 s"
array=${ids% *}
skipped=$(cat "$D"/out/celray-"$array"_*.log | grep -c ', skipped: ' || true)
rendered=$(cat "$D"/out/celray-"$array"_*.log | grep -c ' s -> ' || true)
[ "$skipped" -eq 6 ] && [ "$rendered" -eq 2 ] || fail "the rerun skipped $skipped frames and rendered $rendered (expected 6 and 2)"
for k in 4 5; do
    "$CELRAY" render "$SOURCE/scenes/sphere_point.json" -o "$D/alone.png" --frame "$k" $options 2>/dev/null
    cmp -s "$D/alone.png" "$D/out/turn.000$k.png" || fail "frame $k rerendered differs from frame $k rendered alone"
done
echo "Slurm.FrameArray: 8 frames through a 3-task array, each byte for byte the frame alone; a rerun renders only the missing"
