#!/bin/sh
# Tiles.MergeEqualsUntiled: `celray render --tile I/N` for N = 1, 2, 3, 4, 7 and 16, and --crop,
# merged with `celray merge`, give the untiled render's files byte for byte: the PNG, the EXR
# and the --aov passes, on a scene made here with wide, tapered feature lines (every kind, one
# object with its own wider style), 3x3 samples, a 4-pixel Blackman-Harris filter, shadows and a
# taper and minLength that look along the strokes. Then what merge must refuse, each with one line
# `celray: <file>: ...` and exit 1: a gap (a missing tile), an overlap, tiles of another render,
# of another size, of another format, a file that is no tile; and bad --tile/--crop values.
#
#   tiles_test.sh CELRAY SOURCE_DIR
set -eu
CELRAY=$1
SOURCE=$(cd "$2" && pwd)
D=$(mktemp -d "${TMPDIR:-/tmp}/celray-tiles.XXXXXX")
trap 'rm -rf "$D"' EXIT
fail() {
    echo "Tiles: $*" >&2
    exit 1
}
meshes="$SOURCE/scenes/meshes"
cat > "$D/scene.json" <<JSON
{
  "image":  {"width": 150, "height": 110, "samples": 3, "background": [0.82, 0.86, 0.92],
             "filter": {"type": "blackman-harris", "width": 4}},
  "camera": {"eye": [0.4, 2.4, 5.2], "target": [0, 0.55, 0], "up": [0, 1, 0], "fovy": 40, "near": 0.1, "far": 100},
  "light":  {"position": [2.4, 5.5, 7.5, 1], "color": [1, 1, 1], "ambientStrength": 0.1},
  "toon":   {"preset": "cel"},
  "shadows": true,
  "lines":  {"width": 5, "kinds": ["outline", "crease", "depth", "material", "contour"], "taper": 6, "minLength": 4},
  "objects": [
    {"mesh": "$meshes/ground.ply", "scale": 3.5, "material": {"diffuseColor": [0.75, 0.78, 0.66]}},
    {"mesh": "$meshes/bunny.ply", "translate": [-1.1, -0.04, 0.2], "rotate": [20, 0, 1, 0], "scale": 0.14,
     "material": {"diffuseColor": [0.8, 0.3, 0.2]}, "lines": {"width": 9, "color": [0.1, 0, 0.3]}},
    {"mesh": "$meshes/sphere.ply", "translate": [0.2, 1.0, 0.9], "scale": 0.45, "material": {"diffuseColor": [0.25, 0.45, 0.85]}},
    {"mesh": "$meshes/torus.ply", "translate": [1.75, 0.55, 0.2], "rotate": [55, 1, 0, 0.6], "scale": 0.75,
     "material": {"diffuseColor": [0.55, 0.75, 0.2]}}
  ]
}
JSON
S="$D/scene.json"
"$CELRAY" render "$S" -o "$D/whole.png" --threads 2 2>/dev/null || fail "the untiled PNG render failed"
"$CELRAY" render "$S" -o "$D/whole.exr" --aov "$D/whole.aov.exr" --threads 2 2>/dev/null || fail "the untiled EXR render failed"

for n in ${TILE_COUNTS:-1 2 3 4 7 16}; do
    pngs="" exrs="" aovs=""
    i=1
    while [ "$i" -le "$n" ]; do
        "$CELRAY" render "$S" --tile "$i/$n" -o "$D/t$i.png" 2>"$D/err" || fail "tile $i/$n (PNG) failed: $(cat "$D/err")"
        "$CELRAY" render "$S" --tile "$i/$n" -o "$D/t$i.exr" --aov "$D/t$i.aov.exr" 2>"$D/err" || fail "tile $i/$n (EXR) failed: $(cat "$D/err")"
        pngs="$pngs $D/t$i.png" exrs="$exrs $D/t$i.exr" aovs="$aovs $D/t$i.aov.exr"
        i=$((i + 1))
    done
    # shellcheck disable=SC2086
    "$CELRAY" merge $pngs -o "$D/merged.png" 2>"$D/err" || fail "merging $n PNG tiles failed: $(cat "$D/err")"
    cmp -s "$D/whole.png" "$D/merged.png" || fail "$n PNG tiles merged differ from the untiled PNG"
    # shellcheck disable=SC2086
    "$CELRAY" merge $exrs -o "$D/merged.exr" 2>"$D/err" || fail "merging $n EXR tiles failed: $(cat "$D/err")"
    cmp -s "$D/whole.exr" "$D/merged.exr" || fail "$n EXR tiles merged differ from the untiled EXR"
    # shellcheck disable=SC2086
    "$CELRAY" merge $aovs -o "$D/merged.aov.exr" 2>"$D/err" || fail "merging $n pass tiles failed: $(cat "$D/err")"
    cmp -s "$D/whole.aov.exr" "$D/merged.aov.exr" || fail "$n pass tiles merged differ from the untiled passes"
    [ "$n" -eq 16 ] || rm -f "$D"/t*.png "$D"/t*.exr
done
# A tile is not the untiled image's bytes: the test above compares something a tile changes.
cmp -s "$D/t1.png" "$D/whole.png" && fail "a tile's file equals the whole image's"

# Crops in any order, of any shape, with a thread count of their own.
"$CELRAY" render "$S" --crop 0,0,150,37 -o "$D/c1.png" --threads 1 2>/dev/null || fail "crop 1 failed"
"$CELRAY" render "$S" --crop 0,37,61,110 -o "$D/c2.png" --threads 3 2>/dev/null || fail "crop 2 failed"
"$CELRAY" render "$S" --crop 61,37,150,110 -o "$D/c3.png" 2>/dev/null || fail "crop 3 failed"
"$CELRAY" merge "$D/c3.png" "$D/c1.png" "$D/c2.png" -o "$D/merged.png" 2>"$D/err" || fail "merging crops failed: $(cat "$D/err")"
cmp -s "$D/whole.png" "$D/merged.png" || fail "three crops merged differ from the untiled PNG"

# What merge refuses: one line naming the file, exit 1, and no output written.
refuses() {
    expect=$1
    shift
    rm -f "$D/refused.png" "$D/refused.exr"
    status=0
    "$CELRAY" merge "$@" 2>"$D/err" || status=$?
    [ "$status" -eq 1 ] || fail "merge $* exited $status, expected 1 ($(cat "$D/err"))"
    [ "$(wc -l < "$D/err")" -eq 1 ] || fail "merge $* printed more than one line: $(cat "$D/err")"
    grep -q "^celray: .*$expect" "$D/err" || fail "merge $*: expected '$expect', got: $(cat "$D/err")"
    [ ! -e "$D/refused.png" ] && [ ! -e "$D/refused.exr" ] || fail "merge $* wrote its output although it refused"
}
all16=""
i=1
while [ "$i" -le 16 ]; do all16="$all16 $D/t$i.png"; i=$((i + 1)); done
without5=$(echo "$all16" | sed "s| $D/t5.png||")
# shellcheck disable=SC2086
refuses "refused.png: tile 5/16 (.*) is missing" $without5 -o "$D/refused.png"
# shellcheck disable=SC2086
refuses "t5.png: overlaps .*t5.png" $all16 "$D/t5.png" -o "$D/refused.png"
refuses "c1.png: overlaps .*t1.png" "$D/t1.png" "$D/c1.png" -o "$D/refused.png"
refuses "refused.png: the tiles leave a gap" "$D/c1.png" "$D/c2.png" -o "$D/refused.png"
"$CELRAY" render "$S" --tile 1/16 --line-width 3 -o "$D/other.png" 2>/dev/null || fail "the other render's tile failed"
refuses "other.png: is a tile of another render" "$D/t2.png" "$D/other.png" -o "$D/refused.png"
"$CELRAY" render "$S" --tile 1/16 --size 300x220 -o "$D/big.png" 2>/dev/null || fail "the larger render's tile failed"
refuses "big.png: is a tile of .*another render\|big.png: is a tile of a 300x220 frame" "$D/t2.png" "$D/big.png" -o "$D/refused.png"
"$CELRAY" render "$S" --tile 1/16 -o "$D/t1b.exr" 2>/dev/null || fail "the EXR tile failed"
refuses "t1b.exr: is EXR" "$D/t2.png" "$D/t1b.exr" -o "$D/refused.png"
refuses "t1b.exr: holds the image; .* holds the passes" "$D/t2.aov.exr" "$D/t1b.exr" -o "$D/refused.exr"
refuses "whole.png: is not a celray tile" "$D/whole.png" -o "$D/refused.png"
refuses "refused.exr: the tiles are PNG" "$D/t1.png" -o "$D/refused.exr"
printf 'not a png' > "$D/junk.png"
refuses "junk.png: " "$D/junk.png" -o "$D/refused.png"

# Bad --tile and --crop values: the option named in the first line, usage exit 2, nothing written.
bad() {
    status=0
    "$CELRAY" render "$S" -o "$D/bad.png" "$@" 2>"$D/err" || status=$?
    [ "$status" -eq 2 ] || fail "render $* exited $status, expected 2 ($(cat "$D/err"))"
    head -n 1 "$D/err" | grep -q "^celray: $1 " || fail "render $*: the first line does not name $1: $(cat "$D/err")"
    [ ! -e "$D/bad.png" ] || fail "render $* wrote an image"
}
bad --tile 0/4
bad --tile 5/4
bad --tile 3
bad --tile 1/0
bad --tile a/b
bad --tile -1/4
bad --tile 1/4/2
bad --tile 1/20000
bad --tile 1/1000001
bad --crop 0,0,0,10
bad --crop 0,0,151,10
bad --crop 10,10,5,20
bad --crop 1,2,3
bad --crop -1,0,5,5
bad --tile 1/2 --crop 0,0,5,5
status=0
"$CELRAY" render "$S" --tile 1/2 -o "$D/bad.jpg" 2>"$D/err" || status=$?
[ "$status" -eq 2 ] && grep -q "^celray: -o .*bad.jpg: a tile is written as .png or .exr" "$D/err" || fail "a JPEG tile was not refused: $(cat "$D/err")"
status=0
"$CELRAY" render "$S" --tile 1/2 -o "$D/bad.png" --svg "$D/bad.svg" 2>"$D/err" || status=$?
[ "$status" -eq 2 ] && grep -q "^celray: --svg " "$D/err" || fail "--svg with --tile was not refused: $(cat "$D/err")"
echo "Tiles: 1, 2, 3, 4, 7 and 16 tiles and three crops merge to the untiled PNG, EXR and passes byte for byte; merge refuses what it must"
