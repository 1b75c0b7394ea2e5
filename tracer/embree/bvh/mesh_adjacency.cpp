// TraceScene::Impl::adjacency and joinedEdges: one welded adjacency, and one list of its joined
// edges, per traced mesh, each made on first use.
#include "tracer/embree/bvh/embree_impl.hpp"

namespace celray {

TraceScene::Impl::MeshTopology& TraceScene::Impl::topologyLocked(const TriangleMesh& mesh) const {
    for (MeshTopology& entry : topologies_.built)
        if (entry.mesh == &mesh) return entry;
    topologies_.built.push_back({&mesh, std::make_unique<const TriangleAdjacency>(triangleAdjacency(mesh)), nullptr});
    return topologies_.built.back();
}

const TriangleAdjacency& TraceScene::Impl::adjacency(const TriangleMesh& mesh) const {
    // Held while building: a second render of the same scene waits for the one build rather than
    // making its own (a few hundredths of a second at 1M triangles, once per scene).
    std::lock_guard<std::mutex> lock(topologies_.mutex);
    return *topologyLocked(mesh).adjacency;
}

const JoinedEdges& TraceScene::Impl::joinedEdges(const TriangleMesh& mesh) const {
    std::lock_guard<std::mutex> lock(topologies_.mutex);
    MeshTopology& entry = topologyLocked(mesh);
    if (!entry.joined) entry.joined = std::make_unique<const JoinedEdges>(celray::joinedEdges(mesh, *entry.adjacency));
    return *entry.joined;
}

}  // namespace celray
