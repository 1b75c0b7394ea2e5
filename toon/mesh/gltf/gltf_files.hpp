#pragma once
// The files a glTF file may make celray read besides itself: regular files in the model's folder
// or a folder under it, named by relative URIs. A downloaded model must not read ../../.ssh/id_rsa
// (its bytes would become vertices, and could reach a message or an image), open a FIFO (which
// blocks for ever) or make celray read a 5 GB file it declared as 84 bytes.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "toon/mesh/gltf/gltf_model.hpp"

namespace celray {

// The JSON part of a glTF document held in memory: all of a .gltf, the first chunk of a .glb
// (empty for a .glb too short to have one).
std::string_view gltfJsonText(std::string_view bytes);

// Why `relative` (a URI with its percent-escapes decoded) may not name a file under `folder`: it
// is absolute, climbs out with "..", holds a NUL byte, or leads out through a symbolic link. Empty
// when it may.
std::string outsideFolderReason(const std::string& folder, const std::string& relative);

// tinygltf's file callbacks for one model. FileExists and ReadWholeFile accept only regular files
// (stat before any open) that outsideFolderReason accepts, and a buffer file is read only when its
// size is the byteLength the document declares for it. An empty `folder` reads no file. The first
// refusal is kept, as a phrase starting with the URI, for the error message: tinygltf itself would
// only say "File not found".
class GltfFileAccess {
public:
    GltfFileAccess(std::string folder, std::string_view document);
    tinygltf::FsCallbacks callbacks();
    const std::string& refusal() const { return refusal_; }

private:
    static bool exists(const std::string& path, void* self);
    static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self);
    // The URI part of a path tinygltf joined to the folder, or nothing for a path outside it.
    std::optional<std::string> relativePart(const std::string& path) const;
    bool refuse(const std::string& why);
    std::optional<std::uint64_t> declaredLength(const std::string& relative);

    std::string folder_, prefix_;
    std::string_view document_;
    std::optional<std::multimap<std::string, std::uint64_t>> declared_;  // decoded URI -> byteLength, read when first needed
    std::string refusal_;
};

}  // namespace celray
