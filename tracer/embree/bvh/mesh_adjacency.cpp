// TraceScene::Impl::adjacency: one welded adjacency per traced mesh, made on first use.
#include "tracer/embree/bvh/embree_impl.hpp"

namespace celray {

const TriangleAdjacency& TraceScene::Impl::adjacency(const TriangleMesh& mesh) const {
    // Held while building: a second render of the same scene waits for the one build rather than
    // making its own (a few hundredths of a second at 1M triangles, once per scene).
    std::lock_guard<std::mutex> lock(adjacencies_.mutex);
    for (const auto& entry : adjacencies_.built)
        if (entry.first == &mesh) return *entry.second;
    adjacencies_.built.emplace_back(&mesh, std::make_unique<const TriangleAdjacency>(triangleAdjacency(mesh)));
    return *adjacencies_.built.back().second;
}

}  // namespace celray
