#!/bin/sh
# The README's before/after picture of welding and auto smooth: assimp's Wuson.ply (Debian's
# assimp-testmodels), stored split at every face, as it loads (faceted) and with
# --weld --smooth-angle 30. Usage: scenes/images/wuson_smooth.sh BUILD_FOLDER
set -eu
build=${1:?usage: $0 BUILD_FOLDER}
here=$(dirname "$0")
model=/usr/share/assimp/models/PLY/Wuson.ply
"$build/tracer/cli/celray" render "$model" --size 480x400 -o "$here/wuson_faceted.png"
"$build/tracer/cli/celray" render "$model" --size 480x400 --weld --smooth-angle 30 -o "$here/wuson_smooth.png"
