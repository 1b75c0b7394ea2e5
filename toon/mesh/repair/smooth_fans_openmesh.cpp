#include "toon/mesh/repair/smooth_fans.hpp"

#include <cmath>
#include <mutex>
#include <utility>

#include <OpenMesh/Core/Mesh/TriConnectivity.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace celray {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using Topology = OpenMesh::TriConnectivity;  // connectivity only: positions stay in the flat arrays

// The half-edge mesh of the welded positions, face i being triangle i.
struct HalfedgeMesh {
    Topology topology;
    std::vector<std::uint32_t> cornerVertex;  // 3 per triangle: its vertex in `topology`
    std::vector<std::pair<std::uint32_t, std::uint32_t>> nonManifoldEdges;
    std::size_t isolatedFaces = 0;
};

void buildHalfedgeMesh(const std::vector<std::uint32_t>& welded, std::size_t weldedCount, const std::vector<glm::uvec3>& triangles,
                       HalfedgeMesh& out) {
    // The checks below are OpenMesh's own, made first so that it has no message to print; the one
    // it makes alone (a patch it cannot relink) fails before it changes anything.
    static std::once_flag once;
    std::call_once(once, [] { omerr().disable(); });
    Topology& mesh = out.topology;
    mesh.reserve(weldedCount, triangles.size() * 3 / 2 + 3, triangles.size());
    for (std::size_t v = 0; v < weldedCount; ++v) mesh.new_vertex();
    out.cornerVertex.resize(3 * triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        VertexHandle corners[3];
        for (int k = 0; k < 3; ++k) corners[k] = VertexHandle(int(welded[triangles[i][k]]));
        bool joinable = true;
        for (int k = 0; k < 3; ++k) {
            if (!mesh.is_boundary(corners[k])) joinable = false;
            const HalfedgeHandle h = mesh.find_halfedge(corners[k], corners[(k + 1) % 3]);
            if (h.is_valid() && !mesh.is_boundary(h)) {
                joinable = false;
                out.nonManifoldEdges.emplace_back(corners[k].idx(), corners[(k + 1) % 3].idx());
            }
        }
        FaceHandle face;
        if (joinable) face = mesh.add_face(corners, 3);
        if (!face.is_valid()) {
            for (VertexHandle& c : corners) c = mesh.new_vertex();
            face = mesh.add_face(corners, 3);
            ++out.isolatedFaces;
        }
        for (int k = 0; k < 3; ++k) out.cornerVertex[3 * i + k] = std::uint32_t(corners[k].idx());
    }
}

}  // namespace

double cornerAngle(const std::vector<glm::vec3>& positions, const glm::uvec3& t, int corner) {
    const glm::dvec3 p(positions[t[corner]]);
    const glm::dvec3 a = glm::dvec3(positions[t[(corner + 1) % 3]]) - p;
    const glm::dvec3 b = glm::dvec3(positions[t[(corner + 2) % 3]]) - p;
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

double normalAngle(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 x(a), y(b);
    return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}

SmoothFans smoothFansWithOpenMesh(const SmoothFanInput& in) {
    const std::vector<glm::vec3>& positions = in.positions;
    const std::vector<glm::uvec3>& triangles = in.triangles;
    const std::vector<glm::vec3>& faceNormals = in.faceNormals;
    SmoothFans result;
    HalfedgeMesh halfedges;
    buildHalfedgeMesh(in.welded, in.weldedCount, triangles, halfedges);
    const Topology& mesh = halfedges.topology;
    result.isolatedFaces = halfedges.isolatedFaces;

    // Which edges end a smooth fan: borders, non-manifold edges and edges above the angle.
    std::vector<unsigned char> breaks(mesh.n_edges(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.n_edges(), 1 << 14), [&](const auto& range) {
        for (std::size_t e = range.begin(); e != range.end(); ++e) {
            const EdgeHandle edge{static_cast<int>(e)};
            const FaceHandle f0 = mesh.face_handle(mesh.halfedge_handle(edge, 0));
            const FaceHandle f1 = mesh.face_handle(mesh.halfedge_handle(edge, 1));
            if (!f0.is_valid() || !f1.is_valid())
                breaks[e] = 1;
            else if (normalAngle(faceNormals[std::size_t(f0.idx())], faceNormals[std::size_t(f1.idx())]) > in.limit)
                breaks[e] = 2;
        }
    });
    for (const auto& [a, b] : halfedges.nonManifoldEdges) {
        const HalfedgeHandle h = mesh.find_halfedge(VertexHandle(int(a)), VertexHandle(int(b)));
        if (h.is_valid()) breaks[std::size_t(mesh.edge_handle(h).idx())] = 2;
    }
    for (const unsigned char b : breaks) result.sharpEdges += b == 2;

    // Each vertex walks its ring of outgoing half-edges (the face left of half-edge i and the face
    // left of i + 1 share the edge of i + 1) and sums each fan from its first face, in ring order.
    result.cornerNormals.reset(new glm::vec3[3 * triangles.size()]());
    struct Ring {
        std::vector<HalfedgeHandle> halfedges;
        std::vector<glm::dvec3> fanSums;
        std::vector<int> fanOf;
    };
    tbb::enumerable_thread_specific<Ring> rings;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.n_vertices(), 1 << 12), [&](const auto& range) {
        Ring& ring = rings.local();
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
            const HalfedgeHandle first = mesh.halfedge_handle(VertexHandle(int(v)));
            if (!first.is_valid()) continue;  // every face of this position was isolated
            ring.halfedges.clear();
            HalfedgeHandle h = first;
            do {
                ring.halfedges.push_back(h);
                h = mesh.ccw_rotated_halfedge_handle(h);
            } while (h != first);
            const std::size_t n = ring.halfedges.size();
            std::size_t start = 0;
            while (start < n && !breaks[std::size_t(mesh.edge_handle(ring.halfedges[start]).idx())]) ++start;
            if (start == n) start = 0;  // no break: the whole ring is one fan
            ring.fanSums.clear();
            ring.fanOf.assign(n, -1);
            for (std::size_t j = 0; j < n; ++j) {
                const std::size_t i = (start + j) % n;
                const HalfedgeHandle out = ring.halfedges[i];
                if (j == 0 || breaks[std::size_t(mesh.edge_handle(out).idx())]) ring.fanSums.emplace_back(0.0);
                const FaceHandle face = mesh.face_handle(out);
                if (!face.is_valid()) continue;
                const std::size_t f = std::size_t(face.idx());
                int corner = 0;
                while (halfedges.cornerVertex[3 * f + std::size_t(corner)] != v) ++corner;
                ring.fanSums.back() += glm::dvec3(faceNormals[f]) * cornerAngle(positions, triangles[f], corner);
                ring.fanOf[i] = int(ring.fanSums.size() - 1);
            }
            for (std::size_t i = 0; i < n; ++i) {
                if (ring.fanOf[i] < 0) continue;
                const std::size_t f = std::size_t(mesh.face_handle(ring.halfedges[i]).idx());
                int corner = 0;
                while (halfedges.cornerVertex[3 * f + std::size_t(corner)] != v) ++corner;
                const glm::dvec3 sum = ring.fanSums[std::size_t(ring.fanOf[i])];
                const double length = glm::length(sum);
                // Faces folded flat onto each other cancel; the corner then keeps its face's normal.
                result.cornerNormals[3 * f + std::size_t(corner)] = length > 0.0 ? glm::vec3(sum / length) : faceNormals[f];
            }
        }
    });
    // Isolated faces have vertices of their own above the welded count, walked above like any other.
    return result;
}

}  // namespace celray
