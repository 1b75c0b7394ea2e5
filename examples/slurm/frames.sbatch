#!/bin/sh
# One task of a celray frame array: renders its chunk of the sequence. submit.sh submits it as
#   sbatch --array=0-(chunks-1) frames.sbatch
# with the sequence in the environment (exported by sbatch):
#   CELRAY        the celray program (default: celray on PATH)
#   CELRAY_SCENE  the scene file
#   CELRAY_OUT    the output pattern, e.g. /shared/shot/out.####.png
#   CELRAY_FIRST, CELRAY_LAST, CELRAY_CHUNK   frames FIRST..LAST, CHUNK frames a task
#   CELRAY_ARGS   the other render options (--turntable 240 --lines --samples 3 ...)
# Frames already there are skipped (--skip-existing), so a rerun of a failed task, or of the whole
# array, renders only what is missing.
#SBATCH --job-name=celray-frames
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
set -eu
: "${CELRAY:=celray}" "${CELRAY_CHUNK:=1}"
task=${SLURM_ARRAY_TASK_ID:?run it as an array task: sbatch --array=...}
first=$((CELRAY_FIRST + task * CELRAY_CHUNK))
last=$((first + CELRAY_CHUNK - 1))
[ "$last" -le "$CELRAY_LAST" ] || last=$CELRAY_LAST
# The task's CPUs, however many the node has: the frames do not depend on the thread count.
# CELRAY_ARGS is split into words on purpose (the options, as on a command line).
# shellcheck disable=SC2086
exec "$CELRAY" render "$CELRAY_SCENE" -o "$CELRAY_OUT" --frames "$first-$last" --skip-existing \
    --threads "${SLURM_CPUS_PER_TASK:-0}" $CELRAY_ARGS
