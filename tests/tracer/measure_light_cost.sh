#!/usr/bin/env bash
# Measures what each light beyond the key costs: scenes/lights.json at 1920x1080 with its first 1, 2
# and 3 lights (shadows on for every light), `celray bench` (median of 5 frames) for each.
#   usage: tests/tracer/measure_light_cost.sh BUILD_DIR
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
celray="$(cd "$1" && pwd)/tracer/cli/celray"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for count in 1 2 3; do
  python3 - "$root/scenes/lights.json" "$work/lights_$count.json" "$count" "$root/scenes" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["lights"] = scene["lights"][: int(sys.argv[3])]
for light in scene["lights"]:
    light.pop("shadows", None)  # every light follows the scene's "shadows": true
for o in scene["objects"]:
    o["mesh"] = sys.argv[4] + "/" + o["mesh"]
json.dump(scene, open(sys.argv[2], "w"))
PY
  "$celray" bench "$work/lights_$count.json" --size 1920x1080 --repeat 5 --no-raster --no-startup --csv "$work/$count.csv" --plot "" \
    >"$work/$count.log" 2>&1
  echo "== $count light(s)"
  grep -iE "trace|shade|shadow|frame" "$work/$count.log" | head -12
done
