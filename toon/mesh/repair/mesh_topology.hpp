#pragma once
// Just enough topology to warn a user: non-manifold edges, whether the mesh is closed, and its
// signed volume (a closed mesh wound inward renders black under the seed shader).
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh.hpp>

namespace celray {

struct TopologySummary {
    std::size_t nonManifoldEdges = 0;
    std::size_t boundaryEdges = 0;
    bool closed = false;
    double signedVolume = 0.0;
};

TopologySummary summarizeTopology(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles);

// The volume enclosed, by the divergence theorem: exact for a closed mesh, positive when it is wound
// outward (counter-clockwise seen from outside). Summed in fixed chunks, so any thread count gives
// the same bits.
double signedVolume(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles);

// Positive when the vertex normals point the way the winding does (the usual case), negative when
// they point against it; area weighted.
double normalWindingAgreement(const TriangleMesh& mesh);

}  // namespace celray
