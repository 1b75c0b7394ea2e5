#!/bin/sh
# The dependent last step of a celray frame array (submit.sh: --dependency=afterany:ARRAY): runs
# once every task has ended, whatever their state, and renders the frames still missing (a task
# that failed, was preempted or hit its time limit) with --skip-existing, so the sequence is whole
# when this job ends well. Its log has one line a frame: "skipped" for those
# the array rendered, the time of those it rendered itself. The same environment as frames.sbatch.
#SBATCH --job-name=celray-finish
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
set -eu
: "${CELRAY:=celray}"
# shellcheck disable=SC2086
"$CELRAY" render "$CELRAY_SCENE" -o "$CELRAY_OUT" --frames "$CELRAY_FIRST-$CELRAY_LAST" --skip-existing \
    --threads "${SLURM_CPUS_PER_TASK:-0}" $CELRAY_ARGS
echo "celray: frames $CELRAY_FIRST to $CELRAY_LAST are complete"
