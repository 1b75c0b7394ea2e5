#!/bin/sh
# Submits one celray frame to Slurm as tiles: a job array of N tiles (celray render --tile I/N),
# then a dependent step that renders any tile a failed task left out and merges them into the
# frame (celray merge), byte for byte the frame one process renders. Prints the two job ids.
#
#   examples/slurm/submit_tiles.sh SCENE OUT TILES [render options...]
#   examples/slurm/submit_tiles.sh shot.json /shared/shot/still.png 16 --size 7680x4320 --lines --samples 3
#
# The tiles go to OUT's folder, in OUT_NAME.tiles/ (still.tiles/tile.0001.png ...), the logs beside
# OUT. CELRAY_AOV=/shared/shot/still.passes.exr also renders the passes, tiled and merged the same
# way. SUBMIT_ARGS and CELRAY as for submit.sh.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 SCENE OUT TILES [render options...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
CELRAY_SCENE=$1 CELRAY_OUT=$2 CELRAY_TILES=$3
shift 3
CELRAY_ARGS="$*"
: "${CELRAY:=celray}" "${SUBMIT_ARGS:=}" "${CELRAY_AOV:=}"
CELRAY_TILE_DIR=${CELRAY_OUT%.*}.tiles
mkdir -p "$CELRAY_TILE_DIR"
export CELRAY CELRAY_SCENE CELRAY_OUT CELRAY_TILES CELRAY_ARGS CELRAY_AOV CELRAY_TILE_DIR
logs=$(dirname "$CELRAY_OUT")
# shellcheck disable=SC2086
array=$(sbatch --parsable --export=ALL --array="1-$CELRAY_TILES" --output="$logs/celray-%A_%a.log" $SUBMIT_ARGS "$here/tiles.sbatch")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable --export=ALL --dependency="afterany:$array" --output="$logs/celray-%j-merge.log" $SUBMIT_ARGS "$here/merge.sbatch")
echo "$array ${merge%%;*}"
