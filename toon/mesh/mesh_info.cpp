#include <celray/mesh_info.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <tbb/parallel_for.h>

#include <celray/error.hpp>
#include "toon/mesh/repair/edge_buckets.hpp"
#include "toon/mesh/repair/mesh_topology.hpp"
#include "toon/mesh/repair/vertex_weld.hpp"

// Every edge is classified from an edge map of celray's own (edge_buckets.hpp) rather than from
// OpenMesh's half-edge mesh: OpenMesh's add_face refuses a face on an edge that already has two
// (non-manifold), on an edge its neighbour runs the same way (a winding flip) and at a vertex whose
// fan is already closed, and each refused face would turn its neighbours' edges into false
// borders. The tests hold the counts to OpenMesh's is_boundary() and calc_dihedral_angle() on
// meshes it accepts.

namespace celray {

namespace {

// One use of an edge by a triangle: the edge's larger vertex, and which triangle edge it is
// (3 * triangle + corner, the edge from that corner to the next).
struct EdgeUse {
    std::uint32_t high;
    std::uint32_t slot;
    bool operator<(const EdgeUse& other) const { return high != other.high ? high < other.high : slot < other.slot; }
};

struct ChunkResult {
    std::size_t edges = 0, border = 0, nonManifold = 0, crease = 0, windingFlips = 0;
    std::vector<FeatureEdge> featureEdges;
};

// Fixed chunks of vertices, merged in order, keep the edge list the same for any thread count.
constexpr std::size_t kVerticesPerChunk = std::size_t(1) << 12;

// The mesh with welded indices, without triangles that welding leaves with two corners at one
// position (they have no area and no normal).
struct WeldedTriangles {
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> original;  // index in the mesh per kept triangle; empty when all are kept

    std::uint32_t meshTriangle(std::uint32_t kept) const { return original.empty() ? kept : original[kept]; }
};

WeldedTriangles weldTriangles(const TriangleMesh& mesh, const WeldedVertices& welded) {
    WeldedTriangles result;
    result.triangles.reserve(mesh.triangles.size());
    const std::size_t vertexCount = mesh.positions.size();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        if (t.x >= vertexCount || t.y >= vertexCount || t.z >= vertexCount)
            throw fileError(mesh.source, "triangle " + std::to_string(i) + " references a vertex past the last (" +
                                             std::to_string(vertexCount) + " vertices)");
        const glm::uvec3 w(welded.index[t.x], welded.index[t.y], welded.index[t.z]);
        const bool distinct = w.x != w.y && w.y != w.z && w.z != w.x;
        if (!distinct && result.original.empty()) {
            result.original.resize(i);
            for (std::size_t k = 0; k < i; ++k) result.original[k] = std::uint32_t(k);
        }
        if (!distinct) continue;
        if (!result.original.empty()) result.original.push_back(std::uint32_t(i));
        result.triangles.push_back(w);
    }
    return result;
}

class EdgeClassifier {
public:
    EdgeClassifier(const std::vector<glm::vec3>& positions, const WeldedTriangles& welded, float creaseAngleDegrees,
                   std::vector<std::array<std::uint8_t, 3>>& triangleEdgeKinds)
        : positions_(positions), welded_(welded), triangleEdgeKinds_(triangleEdgeKinds),
          cosLimit_(std::cos(double(creaseAngleDegrees) * 3.14159265358979323846 / 180.0)) {}

    // The edges filed under vertex `low`: [first, last), sorted here.
    void classify(std::uint32_t low, EdgeUse* first, EdgeUse* last, ChunkResult& out) const {
        std::sort(first, last);
        for (EdgeUse* i = first; i != last;) {
            EdgeUse* j = i;
            while (j != last && j->high == i->high) ++j;
            const std::size_t uses = std::size_t(j - i);
            ++out.edges;
            std::uint8_t kind = 0;
            if (uses == 1) {
                kind = kBorderEdge;
                ++out.border;
            } else if (uses > 2) {
                kind = kNonManifoldEdge;
                ++out.nonManifold;
            } else {
                const bool sameWay = runsUpward(i[0].slot, low) == runsUpward(i[1].slot, low);
                if (sameWay) ++out.windingFlips;
                if (isCrease(i[0].slot, i[1].slot, sameWay)) {
                    kind = kCreaseEdge;
                    ++out.crease;
                }
            }
            if (kind != 0) {
                out.featureEdges.push_back(FeatureEdge{low, i->high, kind});
                for (EdgeUse* use = i; use != j; ++use)
                    triangleEdgeKinds_[welded_.meshTriangle(use->slot / 3)][use->slot % 3] = kind;
            }
            i = j;
        }
    }

private:
    bool runsUpward(std::uint32_t slot, std::uint32_t low) const { return welded_.triangles[slot / 3][int(slot % 3)] == low; }

    glm::dvec3 faceNormal(std::uint32_t slot) const {
        const glm::uvec3& t = welded_.triangles[slot / 3];
        const glm::dvec3 p0(positions_[t.x]), p1(positions_[t.y]), p2(positions_[t.z]);
        return glm::cross(p1 - p0, p2 - p0);
    }

    // The angle between the face normals above the limit; a triangle of zero area (collinear
    // corners) has no normal and makes no crease.
    bool isCrease(std::uint32_t slotA, std::uint32_t slotB, bool sameWay) const {
        const glm::dvec3 a = faceNormal(slotA);
        const glm::dvec3 b = sameWay ? -faceNormal(slotB) : faceNormal(slotB);
        const double lengths = std::sqrt(glm::dot(a, a) * glm::dot(b, b));
        return lengths > 0.0 && glm::dot(a, b) < cosLimit_ * lengths;
    }

    const std::vector<glm::vec3>& positions_;
    const WeldedTriangles& welded_;
    std::vector<std::array<std::uint8_t, 3>>& triangleEdgeKinds_;
    double cosLimit_;
};

void addBounds(const TriangleMesh& mesh, MeshInfo& info) {
    if (mesh.positions.empty()) return;
    info.boundsMin = info.boundsMax = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        info.boundsMin = glm::min(info.boundsMin, p);
        info.boundsMax = glm::max(info.boundsMax, p);
    }
}

}  // namespace

MeshInfo describeMesh(const TriangleMesh& mesh, float creaseAngleDegrees) {
    if (!(creaseAngleDegrees >= 0.0f && creaseAngleDegrees <= 180.0f))
        throw fileError(mesh.source, "crease angle " + std::to_string(creaseAngleDegrees) + " is outside 0 to 180 degrees");
    // Edge uses are numbered in 32 bits (3 per triangle).
    if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max() / 3)
        throw fileError(mesh.source, "too many triangles for the edge analysis (" + std::to_string(mesh.triangles.size()) + ")");
    MeshInfo info;
    info.creaseAngleDegrees = creaseAngleDegrees;
    info.vertices = mesh.positions.size();
    info.triangles = mesh.triangles.size();
    info.signedVolume = signedVolume(mesh.positions, mesh.triangles);
    addBounds(mesh, info);

    WeldedVertices welded = weldByPosition(mesh.positions);
    const WeldedTriangles triangles = weldTriangles(mesh, welded);
    info.weldedVertices = welded.positions.size();
    info.triangleEdgeKinds.assign(mesh.triangles.size(), {0, 0, 0});

    const EdgeBuckets<std::uint32_t, EdgeUse> buckets = fileEdgesByLowerVertex<std::uint32_t, EdgeUse>(
        welded.positions.size(), triangles.triangles,
        [](std::uint32_t, std::uint32_t high, std::size_t triangle, int corner) {
            return EdgeUse{high, std::uint32_t(3 * triangle + std::size_t(corner))};
        });
    const EdgeClassifier classifier(welded.positions, triangles, creaseAngleDegrees, info.triangleEdgeKinds);
    const std::size_t vertexCount = welded.positions.size();
    std::vector<ChunkResult> chunks((vertexCount + kVerticesPerChunk - 1) / kVerticesPerChunk);
    tbb::parallel_for(std::size_t(0), chunks.size(), [&](std::size_t c) {
        const std::size_t end = std::min(vertexCount, (c + 1) * kVerticesPerChunk);
        for (std::size_t v = c * kVerticesPerChunk; v < end; ++v)
            classifier.classify(std::uint32_t(v), buckets.begin(v), buckets.end(v), chunks[c]);
    });
    for (ChunkResult& chunk : chunks) {
        info.edges += chunk.edges;
        info.borderEdges += chunk.border;
        info.nonManifoldEdges += chunk.nonManifold;
        info.creaseEdges += chunk.crease;
        info.windingFlipEdges += chunk.windingFlips;
        info.featureEdges.insert(info.featureEdges.end(), chunk.featureEdges.begin(), chunk.featureEdges.end());
    }
    info.closed = !triangles.triangles.empty() && info.borderEdges == 0 && info.nonManifoldEdges == 0;
    info.weldedPositions = std::move(welded.positions);
    info.weldedIndex = std::move(welded.index);
    return info;
}

}  // namespace celray
