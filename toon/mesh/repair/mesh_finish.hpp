#pragma once
// What every mesh goes through once its arrays exist, whether a file reader or a host program made
// them: the checks (finite coordinates, indices in range), the repairs (zero-area triangles dropped,
// broken file normals recomputed, scaled ones renormalised), normals by OpenMesh's rule where there
// are none, the optional flip, and the topology summary behind the user's warnings.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <celray/mesh_loader.hpp>

namespace celray {

// What the reader knew that the arrays do not say.
struct MeshInput {
    std::size_t faces = 0;                   // polygons as the source had them (0: the triangles)
    std::size_t repeatedIndexTriangles = 0;  // dropped by the reader already (a corner repeated)
    // The reader computed the normals by the same rule, from the surface before it split vertices
    // (an OBJ split by texture coordinates only): kept, also for --recompute-normals.
    bool normalsComputed = false;
    // Where the reader split file positions into several vertices by their normal or texture
    // indices (an OBJ's corners), each vertex's position; null where every vertex is its own. Normals
    // computed from the faces are summed per position, so such splits show no crease.
    std::shared_ptr<const std::vector<std::uint32_t>> positionOfVertex;
    std::chrono::steady_clock::time_point readStart = std::chrono::steady_clock::now();
};

// `name` starts every message. Throws Error("<name>: <what is wrong>").
LoadedMesh finishMesh(MeshArrays arrays, const std::string& name, const MeshLoadOptions& options, const MeshInput& input);

}  // namespace celray
