// The fast path's entry: map the file, read it if the fast readers take it, finish it as every
// mesh is finished.
#include "toon/mesh/binary/fast_binary_mesh.hpp"

#include "toon/mesh/mapped_file.hpp"
#include "toon/mesh/repair/mesh_finish.hpp"

namespace celray {

std::optional<LoadedMesh> loadBinaryMeshFast(const std::string& path, const std::string& extension, const MeshLoadOptions& options,
                                             std::chrono::steady_clock::time_point start) {
    if (extension != ".ply" && extension != ".stl") return std::nullopt;
    std::optional<FastMeshArrays> fast;
    {
        const MappedFile file(path);
        if (!file.data()) return std::nullopt;  // empty or unmappable: the readers' path says why
        fast = extension == ".ply" ? readBinaryPlyFast(file.data(), file.size()) : readBinaryStlFast(file.data(), file.size());
    }
    if (!fast) return std::nullopt;
    MeshInput input;
    input.faces = fast->faces;
    input.repeatedIndexTriangles = fast->repeatedIndexTriangles;
    input.readStart = start;
    return finishMesh(std::move(fast->arrays), path, options, input);
}

}  // namespace celray
