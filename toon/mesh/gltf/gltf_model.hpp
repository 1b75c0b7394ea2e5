#pragma once
// tinygltf, configured once for all of celray: every file that includes tiny_gltf.h must see the
// same macros (they change the TinyGLTF class), so it is included through this header only.
//
// Images are never decoded here: an embedded image keeps its encoded bytes (the texture code
// decodes it), an external one only its URI, so a missing texture file is not a parse failure and
// no image library is linked into the mesh folder.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace celray {

// Parses a .gltf (JSON, buffers external or as data URIs) or .glb (binary) held in memory; the
// container is told by its magic bytes, not the name. External buffers are read from `baseDir` and
// the folders under it only, regular files of their declared size (gltf_files.hpp); an empty
// `baseDir` reads none. tinygltf's warnings are appended to `warnings` as full lines
// "<name>: <what>". Throws Error("<name>: <what>"): a refused file, or tinygltf's error on one
// line, each of its messages cut as quoted input is.
tinygltf::Model parseGltf(const std::string& bytes, const std::string& name, const std::string& baseDir,
                          std::vector<std::string>& warnings);

// The file read and parsed. Throws Error("<path>: ...") as requireReadableFile and parseGltf do.
tinygltf::Model readGltfFile(const std::string& path, std::vector<std::string>& warnings);

}  // namespace celray
