#!/usr/bin/env bash
# Writes the fuzzers' seed corpora: make_seeds.sh SCENE_FOLDER MESH_FOLDER [OBJ_FOLDER [GLTF_FOLDER]].
# Scene seeds are the bundled scenes plus small hand-written ones; mesh seeds are a small file of
# each format and variant the readers know, each prefixed with the byte that makes
# fuzz_mesh_loader pick its extension (0 .obj, 1 .ply, 2 .off, 3 .stl).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
scenes=$1 meshes=$2 objs=${3:-} gltf=${4:-}
mkdir -p "$scenes" "$meshes"

cp "$root"/scenes/*.json "$scenes"/
printf '{"objects": [{"mesh": "a.obj"}]}' >"$scenes/minimal.json"
# Issue 15: cameras and transforms that once aborted in Embree or drew a wrong picture, now traced.
printf '{"camera": {"near": 0.1, "far": 1e7}, "objects": [{"mesh": "a.obj"}]}' >"$scenes/far_planes.json"
printf '{"camera": {"eye": [5e11, 1, 1], "far": 1e12, "near": 1}, "shadows": true, "objects": [{"mesh": "a.obj", "scale": 1e10}]}' >"$scenes/far_eye.json"
printf '{"objects": [{"mesh": "a.obj", "matrix": [1,0,0,1, 0,1,0,1, 0,0,1,1, 0,0,0,1]}]}' >"$scenes/non_affine.json"
printf '{"image": {"width": 64, "height": 32, "samples": 2, "background": [0, 0, 0]},\n "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy": 45, "near": 0.1, "far": 10},\n "light": {"position": [1, 2, 3, 0], "color": [1, 1, 1], "ambientStrength": 0.2},\n "toon": {"preset": "point", "lighting": "point", "bandThreshold": 0.3, "highlightThreshold": 0.9},\n "shadows": true,\n "objects": [{"mesh": "m.ply", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "translate": [0, 1, 0], "rotate": [30, 0, 1, 0], "scale": [1, 2, 1], "flipNormals": true,\n              "material": {"diffuseColor": [1, 0, 0], "opacity": 1, "shininess": 2}}]}\n' >"$scenes/every_key.json"
printf '{"toon": {"preset": "cel", "bands": [{"above": 0, "level": 0.3}, {"above": 0.5, "color": [1, 0.5, 0]}], "softness": 0.1, "shadowTint": [0.5, 0.5, 0.8],\n "highlight": {"threshold": 0.9, "multiplier": 1.4, "softness": 0.02, "allowDarker": false}, "rim": {"threshold": 0.3, "width": 0.05, "color": [1, 1, 1], "litSideOnly": true}},\n "objects": [{"mesh": "a.obj"}]}\n' >"$scenes/toon_model.json"

seed() { # seed NAME SELECTOR-BYTE (file body on stdin)
  { printf "\\x$2"; cat; } >"$meshes/$1"
}
cube_v='0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n'
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvn 0 0 1\nvt 0 0\nf 1 4 3 2\nf 5/1 6/1 7/1 8/1\nf 1//1 2//1 6//1 5//1\nf 2 3 7 6\nf 3 4 8 7\nf -5 -8 -4 -1\n' | seed cube.obj 00
printf "OFF\n8 6 0\n${cube_v}4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n" | seed cube.off 02
printf 'NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n' | seed normals.off 02
printf 'COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2 255 255 255\n' | seed colours.off 02
# Binary OFF: counts 3 1 0, three vertices, one triangle.
printf 'OFF BINARY\n\x03\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\x03\0\0\0\0\0\0\0\x01\0\0\0\x02\0\0\0' | seed binary.off 02
printf "ply\nformat ascii 1.0\ncomment seed\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n${cube_v}4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n" | seed cube.ply 01
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty float s\nproperty float t\nelement face 1\nproperty list uchar int vertex_indices\nproperty uchar red\nend_header\n0 0 0 0 0 1 255 0 0 0 0\n1 0 0 0 0 1 0 255 0 1 0\n0 1 0 0 0 1 0 0 255 0 1\n3 0 1 2 7\n' | seed attributes.ply 01
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\x03\0\0\0\0\x01\0\0\0\x02\0\0\0' | seed little.ply 01
printf 'ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nelement face 1\nproperty list uint16 uint vertex_index\nend_header\n\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x3f\xf0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x3f\xf0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x03\0\0\0\0\0\0\0\x01\0\0\0\x02' | seed big.ply 01
cp "$root/scenes/meshes/ground.ply" /dev/stdout | seed ground.ply 01
printf 'solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n' | seed ascii.stl 03
# Issue 15: the variants a reader once misread or refused for the wrong reason.
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty list uchar int extra\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 2 7 8 0 0\n1 0 0 0\n0 1 5 1 0\n3 0 1 2\n' | seed vertex_list.ply 01
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty list uchar int extra\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\0\0\0\0\0\0\0\0\0\0\0\0\x01\x07\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\x03\0\0\0\0\x01\0\0\0\x02\0\0\0' | seed vertex_list_binary.ply 01
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1.0 0.0 0.0\n' | seed face_colour.off 02
printf 'OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' | seed counts_on_header.off 02
printf 'OFF BINARY\n\0\0\0\x03\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x3f\x80\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x3f\x80\0\0\0\0\0\0\0\0\0\x03\0\0\0\0\0\0\0\x01\0\0\0\x02' | seed big_endian.off 02
printf 'solid t\n facet normal 0 0 1\n  outer loop\n   vertex nan 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n' | seed nan.stl 03
# Issue 28: a UTF-8 byte-order mark before each text header.
printf '\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' | seed bom.obj 00
printf '\xef\xbb\xbfply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' | seed bom.ply 01
printf '\xef\xbb\xbfOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' | seed bom.off 02
printf '\xef\xbb\xbfsolid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n' | seed bom.stl 03
{ head -c 80 /dev/zero; printf '\x01\0\0\0'; printf '\0\0\0\0\0\0\0\0\0\0\x80\x3f'; printf '\0\0\0\0\0\0\0\0\0\0\0\0'; printf '\0\0\x80\x3f\0\0\0\0\0\0\0\0'; printf '\0\0\0\0\0\0\x80\x3f\0\0\0\0'; printf '\0\0'; } | seed binary.stl 03
# Issue 10: the fast binary path (fast_ply.cpp, fast_stl.cpp): polygons fanned, a repeated corner, normals,
# texture coordinates and material slots, in both byte orders; binary STL with welded corners and a facet
# whose corners weld together.
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float s\nproperty float t\nelement face 3\nproperty list uchar int vertex_indices\nproperty int material_index\nend_header\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x3f\x00\x00\x00\x3f\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x3f\x00\x00\x00\x3f\x04\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00\x03\x00\x00\x00\x01\x00\x00\x00\x03\x00\x00\x00\x00\x01\x00\x00\x00\x04\x00\x00\x00\x00\x00\x00\x00\x05\x01\x00\x00\x00\x02\x00\x00\x00\x04\x00\x00\x00\x04\x00\x00\x00\x03\x00\x00\x00\x02\x00\x00\x00' | seed fast_polygons_le.ply 01
printf 'ply\nformat binary_big_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float texture_u\nproperty float texture_v\nelement face 3\nproperty list uchar int vertex_indices\nproperty int material_index\nend_header\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x3f\x80\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x3f\x00\x00\x00\x3f\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x3f\x00\x00\x00\x3f\x00\x00\x00\x04\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00\x03\x00\x00\x00\x01\x03\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x04\x00\x00\x00\x00\x05\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00\x04\x00\x00\x00\x04\x00\x00\x00\x03\x00\x00\x00\x02' | seed fast_polygons_be.ply 01
printf '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x03\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x40\x00\x00\x00\x40\x00\x00\x00\x40\x00\x00\x00\x40\x00\x00\x00\x40\x00\x00\x00\x40\x00\x00\x40\x40\x00\x00\x00\x40\x00\x00\x00\x40\x00\x00' | seed fast_welded.stl 03

# fuzz_obj: an OBJ, then a NUL byte and the MTL file its "mtllib f.mtl" reads.
if [ -n "$objs" ]; then
  mkdir -p "$objs"
  cube_obj='mtllib f.mtl\no cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl red\nf 1/1/1 4/4/1 3/3/1 2/2/1\nf 5/1/2 6/2/2 7/3/2 8/4/2\nusemtl blue\nf 1//3 2//3 6//3 5//3\nf 2//4 3//4 7//4 6//4\ng top\ns 1\nf 3 4 8 7\nf -5/-4/-1 -8/-3/-1 -4/-2/-1 -1/-1/-1\n'
  mtl='newmtl red\nKa 0.1 0 0\nKd 0.9 0.1 0.1\nKs 1 1 1\nNs 20\nd 0.5\nKe 0 0 0\nmap_Kd -clamp on tex/red.png\nnewmtl blue\nKd 0.1 0.1 0.9\nTr 0.25\nillum 2\n'
  printf "${cube_obj}\\0${mtl}" >"$objs/cube_mtl"
  printf "${cube_obj}" >"$objs/cube_no_mtl"
  printf 'v 0 0 0\r\nv 1 \\\r\n 0 0\r\nv 0 1 0\r\nf 1 \\\n2 3\r\n' >"$objs/continuation_crlf"
  printf 'mtllib f.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl missing\nf 1 2 3\n\0newmtl other\nKd 1 1 1\n' >"$objs/missing_name"
  # Issue 28: byte-order marks on the OBJ and its MTL, a library named twice, an index past 2^40, split normals with a zero one.
  printf '\xef\xbb\xbfmtllib f.mtl f.mtl\nmtllib ./f.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n\0\xef\xbb\xbfnewmtl a\nKd 1 0 0\nnewmtl a\nKd 0 1 0\n' >"$objs/byte_order_marks"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\nf 1/1/-123456789012345678901234 2 3\n' >"$objs/huge_index"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nvn 0 0 1\nvn 0 0 0\nvt 0 0\nvt 1 1\nf 1/1/1 2/1/1 3/1/1\nf 2/2/2 4/2/2 3/2/2\n' >"$objs/split_zero_normal"
fi

# glTF seeds for fuzz_gltf: one triangle (positions, normals, texture coordinates, 16-bit indices)
# in a data-URI buffer, placed by nodes with TRS and matrix transforms, with a material, a
# texture, a camera and a light; variants without normals, as a strip, with a sparse accessor;
# sparse-only accessors, wrapped offsets and images in buffer views.
if [ -n "$gltf" ]; then
  mkdir -p "$gltf"
  buffer='"buffers": [{"byteLength": 104, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAA="}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                 {"buffer": 0, "byteOffset": 72, "byteLength": 24}, {"buffer": 0, "byteOffset": 96, "byteLength": 6},
                 {"buffer": 0, "byteOffset": 96, "byteLength": 8}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
               {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
               {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                "sparse": {"count": 1, "indices": {"bufferView": 4, "componentType": 5123}, "values": {"bufferView": 1}}}]'
  printf '{"asset": {"version": "2.0"}, %s,\n "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],\n "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1], "baseColorTexture": {"index": 0}}, "emissiveFactor": [0, 0.1, 0], "normalTexture": {"index": 0}}],\n "textures": [{"source": 0, "sampler": 0}], "samplers": [{"wrapS": 33071}], "images": [{"uri": "t.png"}],\n "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}],\n "extensionsUsed": ["KHR_lights_punctual"], "extensions": {"KHR_lights_punctual": {"lights": [{"type": "spot", "spot": {}}]}},\n "nodes": [{"mesh": 0, "children": [1], "translation": [1, 2, 3], "rotation": [0, 0.7071, 0, 0.7071], "scale": [1, -1, 1]},\n           {"mesh": 0, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1]}, {"camera": 0}, {"extensions": {"KHR_lights_punctual": {"light": 0}}}],\n "scenes": [{"nodes": [0, 2, 3]}], "scene": 0}\n' "$buffer" >"$gltf/full.gltf"
  printf '{"asset": {"version": "2.0"}, %s,\n "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}, {"attributes": {"POSITION": 4}, "mode": 5}, {"attributes": {"POSITION": 0}, "mode": 6}, {"attributes": {"POSITION": 0}, "mode": 1}]}],\n "nodes": [{"mesh": 0}]}\n' "$buffer" >"$gltf/modes.gltf"
  printf '{"asset": {"version": "2.0"}, "extensionsRequired": ["KHR_draco_mesh_compression"], %s, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}]}\n' "$buffer" >"$gltf/required.gltf"
  # Issue 28: an embedded texture whose 69-byte PNG header claims 60000 x 60000 pixels, as a data URI
  # and in a buffer view of a second buffer (the image callback copies the bytes; the claim is
  # refused when the texture is read).
  claim='iVBORw0KGgoAAAANSUhEUgAA6mAAAOpgCAIAAAAPsOIVAAAADElEQVR4nGNgIA4AAAAoAAE1VHKEAAAAAElFTkSuQmCC'
  textured='"meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],
 "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}], "textures": [{"source": 0}], "nodes": [{"mesh": 0}]'
  printf '{"asset": {"version": "2.0"}, %s,\n %s,\n "images": [{"uri": "data:image/png;base64,%s"}]}\n' "$buffer" "$textured" "$claim" >"$gltf/claimed_image_uri.gltf"
  claimed_buffer=$(printf '%s' "$buffer" | sed 's/AAAA="}],$/AAAA="}, {"byteLength": 69, "uri": "data:application\/octet-stream;base64,'"$claim"'"}],/; s/"byteLength": 8}\]/"byteLength": 8}, {"buffer": 1, "byteOffset": 0, "byteLength": 69}]/')
  printf '{"asset": {"version": "2.0"}, %s,\n %s,\n "images": [{"bufferView": 5, "mimeType": "image/png"}]}\n' "$claimed_buffer" "$textured" >"$gltf/claimed_image_view.gltf"
  # Issue 28: the shapes that once crashed or took gigabytes. Accessor 5 is sparse only (no buffer
  # view): zeros with vertices 1 and 2 replaced from view 0 (indices 1, 2 of the 16-bit view 4).
  views="${buffer%%\"accessors\"*}"
  sparse_only='{"componentType": 5126, "count": %s, "type": "VEC3", "sparse": {"count": 2, "indices": {"bufferView": 4, "byteOffset": 2, "componentType": 5123}, "values": {"bufferView": 0, "byteOffset": 12}}}'
  accessors='"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}, {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"}'
  for count in 3 16777216; do
    printf "{\"asset\": {\"version\": \"2.0\"}, %s %s, ${sparse_only}, ${sparse_only}, ${sparse_only}, ${sparse_only}],\n \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 2}}, {\"attributes\": {\"POSITION\": 5}, \"indices\": 1}]}], \"nodes\": [{\"mesh\": 0}]}\n" \
      "$views" "$accessors" $count $count $count $count >"$gltf/sparse_only_$count.gltf"
  done
  # Offsets that wrap "offset + size <= length" (2^64 - 36, 2^64 - 6, a view at 2^64 - 36).
  printf '{"asset": {"version": "2.0"}, %s "accessors": [{"bufferView": 0, "byteOffset": 18446744073709551580, "componentType": 5126, "count": 3, "type": "VEC3"},\n {"bufferView": 3, "byteOffset": 18446744073709551610, "componentType": 5123, "count": 3, "type": "SCALAR"}, {"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"}],\n "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}, {"attributes": {"POSITION": 2}, "indices": 1}]}], "nodes": [{"mesh": 0}]}\n' \
    "${views%]*}, {\"buffer\": 0, \"byteOffset\": 18446744073709551580, \"byteLength\": 36}]," >"$gltf/wrapped_offsets.gltf"
  # Images in buffer views: one inside the buffer, one running 1 MB past it, one at 2^64 - 8.
  for view in "96 8" "96 1000000" "18446744073709551608 16"; do
    offset=${view% *} length=${view#* }
    printf '{"asset": {"version": "2.0"}, %s %s, "images": [{"bufferView": 5, "mimeType": "image/png"}], "textures": [{"source": 0}],\n "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 2}, "material": 0}]}], "nodes": [{"mesh": 0}]}\n' \
      "${views%]*}, {\"buffer\": 0, \"byteOffset\": $offset, \"byteLength\": $length}]," "\"accessors\"${buffer#*\"accessors\"}" >"$gltf/image_view_${offset}_$length.gltf"
  done
fi
