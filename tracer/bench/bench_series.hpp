#pragma once
// The bench's generated series: one shape, the latitude-longitude sphere of
// makeSphereWithTriangles, tessellated to each requested triangle count and written as binary PLY
// with vertex normals, so every case goes through the same loader path a user's mesh does.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "toon/base/temporary_registry.hpp"

namespace celray::bench {

// "10k,100k,1m,10m" -> {10000, 100000, 1000000, 10000000}. Suffixes k and m (either case), plain
// numbers accepted; throws Error on anything else or on a count under 100 or over 200m.
std::vector<std::size_t> parseSeries(const std::string& text);

// 1000 -> "1k", 1500000 -> "1.5m", 250 -> "250".
std::string countLabel(std::size_t count);

// Writes sphere-<label>.ply into `folder` (which must exist) and returns its path and the
// triangle count it really has (the tessellation rounds to whole rings).
struct SeriesMesh {
    std::string path;
    std::size_t triangles = 0;
};
SeriesMesh writeSeriesMesh(const std::string& folder, std::size_t triangles);

// The many-objects case: `objects` objects sharing one sphere of 8,960 triangles (instanced, one
// BVH for the mesh), on a square grid seen from above at an angle, 1920x1080. Writes
// sphere-9k.ply and instances-<label>.json into `folder` and returns the scene's path.
std::string writeInstanceScene(const std::string& folder, std::size_t objects);

// A fresh folder under the system's temporary folder, removed with its files on destruction; also
// registered as a scratch folder (temporary_registry.hpp), so an interrupt that ends the process at
// once (its grace period over, or a second Ctrl-C) removes it too.
class ScratchFolder {
public:
    ScratchFolder();
    ~ScratchFolder();
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::unique_ptr<RegisteredTemporary> registered_;
};

}  // namespace celray::bench
