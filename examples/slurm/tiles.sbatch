#!/bin/sh
# One task of a celray tile array: renders tile SLURM_ARRAY_TASK_ID of CELRAY_TILES. submit_tiles.sh
# submits it as
#   sbatch --array=1-N tiles.sbatch
# with the frame in the environment (exported by sbatch):
#   CELRAY         the celray program (default: celray on PATH)
#   CELRAY_SCENE   the scene file
#   CELRAY_TILES   N, the number of tiles
#   CELRAY_TILE_DIR where the tiles go (tile.0001.png ...; the extension is CELRAY_OUT's)
#   CELRAY_OUT     the merged frame (only its extension is read here)
#   CELRAY_AOV     the merged passes, or empty
#   CELRAY_ARGS    the other render options (--lines --samples 3 ...)
# A tile already there is skipped (--skip-existing), so a rerun renders only what is missing.
#SBATCH --job-name=celray-tiles
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
set -eu
: "${CELRAY:=celray}" "${CELRAY_AOV:=}"
task=${SLURM_ARRAY_TASK_ID:?run it as an array task: sbatch --array=1-N ...}
name=$(printf 'tile.%04d' "$task")
set -- -o "$CELRAY_TILE_DIR/$name.${CELRAY_OUT##*.}"
[ -z "$CELRAY_AOV" ] || set -- "$@" --aov "$CELRAY_TILE_DIR/$name.passes.exr"
# shellcheck disable=SC2086
exec "$CELRAY" render "$CELRAY_SCENE" "$@" --tile "$task/$CELRAY_TILES" --skip-existing \
    --threads "${SLURM_CPUS_PER_TASK:-0}" $CELRAY_ARGS
