#!/bin/sh
# Submits a celray sequence to Slurm: a job array of frame chunks, then a dependent step that
# renders anything a failed task left out. Prints the two job ids.
#
#   examples/slurm/submit.sh SCENE OUT_PATTERN FIRST LAST CHUNK [render options...]
#   examples/slurm/submit.sh shot.json /shared/shot/out.####.png 1 240 10 --turntable 240 --lines
#
# SBATCH_* variables and sbatch's own options in SUBMIT_ARGS (e.g. "--partition=render --time=1:00:00")
# pass through; CELRAY names the celray program the nodes run (default: celray on PATH).
set -eu
[ $# -ge 5 ] || { echo "usage: $0 SCENE OUT_PATTERN FIRST LAST CHUNK [render options...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
CELRAY_SCENE=$1 CELRAY_OUT=$2 CELRAY_FIRST=$3 CELRAY_LAST=$4 CELRAY_CHUNK=$5
shift 5
CELRAY_ARGS="$*"
: "${CELRAY:=celray}" "${SUBMIT_ARGS:=}"
export CELRAY CELRAY_SCENE CELRAY_OUT CELRAY_FIRST CELRAY_LAST CELRAY_CHUNK CELRAY_ARGS
tasks=$(( (CELRAY_LAST - CELRAY_FIRST) / CELRAY_CHUNK ))
logs=$(dirname "$CELRAY_OUT")
# shellcheck disable=SC2086
array=$(sbatch --parsable --export=ALL --array="0-$tasks" --output="$logs/celray-%A_%a.log" $SUBMIT_ARGS "$here/frames.sbatch")
array=${array%%;*}
# shellcheck disable=SC2086
finish=$(sbatch --parsable --export=ALL --dependency="afterany:$array" --output="$logs/celray-%j-finish.log" $SUBMIT_ARGS "$here/finish.sbatch")
echo "$array ${finish%%;*}"
