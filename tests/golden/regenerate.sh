#!/usr/bin/env bash
# Regenerates the golden images and the README's pictures with the celray built in BUILD_DIR:
#   scenes/images/golden/<scene>.png          celray render scenes/<scene>.json   (every bundled scene)
#   scenes/images/golden/<scene>_raster.png   celray raster scenes/<scene>.json
#   scenes/images/default.png                 celray render scenes/default.json   (the README's picture)
#   scenes/images/default_lines.png           celray render scenes/default.json --lines --shadows
#   scenes/images/compare_side_by_side.png    side_by_side.png of celray compare scenes/default.json
#   scenes/images/gltf_textured.png           celray render BoxTextured.glb (assimp-testmodels) --lines --preset point
#   scenes/images/presets.png, toon_model.png tests/golden/toon_model_pictures.py (the presets; the toon model's options)
#   scenes/images/filters.png, passes.png     tests/golden/output_pictures.py (the reconstruction filters; the render passes)
# Each at the scene's own size. scenes/images/bench.png is a measured plot and is left alone.
#
# This is the only way these files change: run it for a deliberate change of the look, look at what
# it wrote, and say in the commit why the look changed (tests/golden/README.md).
#
#   usage: tests/golden/regenerate.sh BUILD_DIR
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "$1" && pwd)"
celray="$build/tracer/cli/celray"
if [[ ! -x $celray || ! -x $build/examples/passes_sheet ]]; then
  echo "$0: $celray or $build/examples/passes_sheet: not found; build first (ninja -C $1)" >&2
  exit 1
fi

# The raster goldens are Mesa llvmpipe's, on any machine: a GPU driver rounds differently, so the
# EGL device route (which would pick a GPU) is not taken and Mesa is told to stay in software.
# golden_images_test renders the same way.
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
gl=(--gl-platform surfaceless)

# Render everything into a temporary folder first and replace the files only when all succeeded,
# so a failure leaves the previous images in place.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/golden"

cd "$root"  # scene paths as the README writes them
shopt -s nullglob
scenes=(scenes/*.json)
if [[ ${#scenes[@]} -eq 0 ]]; then
  echo "$0: no scenes/*.json in $root" >&2
  exit 1
fi
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  echo "rendering $scene" >&2
  "$celray" render "$scene" -o "$work/golden/$name.png"
  # (for a scene with shadows on, raster notes that it has none: expected)
  "$celray" raster "${gl[@]}" "$scene" -o "$work/golden/${name}_raster.png"
done
"$celray" render scenes/default.json -o "$work/default.png"
"$celray" render scenes/default.json --lines --shadows -o "$work/default_lines.png"
"$celray" render /usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb --size 640x480 --lines --preset point \
  -o "$work/gltf_textured.png"
# compare exits 1 when a pixel is unexplained: a real raster/trace disagreement, which must be
# fixed, not frozen into the README picture.
if ! "$celray" compare "${gl[@]}" scenes/default.json -o "$work/compare" >"$work/compare.log"; then
  cat "$work/compare.log" >&2
  echo "$0: celray compare scenes/default.json failed; nothing was changed" >&2
  exit 1
fi

# Everything rendered: replace. Goldens of scenes that no longer exist go too.
mkdir -p scenes/images/golden
rm -f scenes/images/golden/*.png
cp "$work"/golden/*.png scenes/images/golden/
cp "$work/default.png" scenes/images/default.png
cp "$work/default_lines.png" scenes/images/default_lines.png
cp "$work/gltf_textured.png" scenes/images/gltf_textured.png
cp "$work/compare/side_by_side.png" scenes/images/compare_side_by_side.png
python3 "$root/tests/golden/toon_model_pictures.py" "$build"
python3 "$root/tests/golden/output_pictures.py" "$build"

echo "wrote:"
total=0
for file in scenes/images/golden/*.png scenes/images/default.png scenes/images/default_lines.png scenes/images/compare_side_by_side.png; do
  bytes=$(stat -c %s "$file")
  total=$((total + bytes))
  printf '  %-45s %6d KB\n' "$file" $(((bytes + 1023) / 1024))
  # Goldens live in git: a PNG over ~1 MB means a scene too large to keep at its own size.
  if ((bytes > 1024 * 1024)); then echo "  warning: $file is over 1 MB" >&2; fi
done
printf '  %-45s %6d KB\n' "total" $(((total + 1023) / 1024))
echo "look at them, then commit them saying why the look changed (tests/golden/README.md)"
