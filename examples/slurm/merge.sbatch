#!/bin/sh
# The dependent last step of a celray tile array (submit_tiles.sh: --dependency=afterany:ARRAY):
# runs once every task has ended, whatever their state, renders each tile still missing (a task
# that failed, was preempted or hit its time limit; --skip-existing skips the others), then merges
# the tiles into the frame with `celray merge`, which checks they are one complete set of one
# render. The same environment as tiles.sbatch.
#SBATCH --job-name=celray-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
set -eu
: "${CELRAY:=celray}" "${CELRAY_AOV:=}"
ext=${CELRAY_OUT##*.}
tiles="" passes=""
i=1
while [ "$i" -le "$CELRAY_TILES" ]; do
    name=$(printf 'tile.%04d' "$i")
    set -- -o "$CELRAY_TILE_DIR/$name.$ext"
    [ -z "$CELRAY_AOV" ] || set -- "$@" --aov "$CELRAY_TILE_DIR/$name.passes.exr"
    # shellcheck disable=SC2086
    "$CELRAY" render "$CELRAY_SCENE" "$@" --tile "$i/$CELRAY_TILES" --skip-existing \
        --threads "${SLURM_CPUS_PER_TASK:-0}" $CELRAY_ARGS
    tiles="$tiles $CELRAY_TILE_DIR/$name.$ext"
    passes="$passes $CELRAY_TILE_DIR/$name.passes.exr"
    i=$((i + 1))
done
# shellcheck disable=SC2086
"$CELRAY" merge $tiles -o "$CELRAY_OUT"
# shellcheck disable=SC2086
[ -z "$CELRAY_AOV" ] || "$CELRAY" merge $passes -o "$CELRAY_AOV"
echo "celray: $CELRAY_TILES tiles merged -> $CELRAY_OUT"
