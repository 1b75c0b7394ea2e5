#include "tracer/embree/lines/mesh_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <tbb/parallel_for.h>

#include "toon/mesh/repair/vertex_weld.hpp"

namespace celray {

namespace {

// One edge of a mesh welded by position: its welded end points, a vertex of each end (for the
// position), the triangle on each side (t1 = kNoTriangle: none, a border or a non-manifold edge) and
// whether the shading is smooth across.
struct WeldedEdge {
    std::uint32_t weldA, weldB;
    std::uint32_t vertexA, vertexB;
    std::uint32_t t0, t1;
    bool smooth;
};

struct MeshTopology {
    std::vector<std::uint32_t> weld;  // per vertex: the index of its position among the distinct ones
    std::vector<WeldedEdge> edges;    // in triangle order: each edge once, under its lower triangle
};

// The edges from the traced scene's adjacency (shared with the line pass): an edge between two
// triangles once, from the lower-numbered one; a border edge from its triangle.
MeshTopology topologyOf(const TriangleMesh& mesh, const TriangleAdjacency& adjacency) {
    MeshTopology topology;
    topology.weld = weldByPosition(mesh.positions).index;
    const std::vector<std::uint32_t>& weld = topology.weld;
    const std::size_t triangles = mesh.triangles.size();
    // Per triangle, how many edges it files: counted in parallel, then filled in order.
    std::vector<std::uint32_t> first(triangles + 1, 0);
    auto files = [&](std::size_t t, std::uint32_t k) {
        const glm::uvec3& tri = mesh.triangles[t];
        const std::uint32_t other = adjacency.across[t][k];
        return weld[tri[k]] != weld[tri[(k + 1) % 3]] && (other == kNoTriangle || t < other);
    };
    tbb::parallel_for(std::size_t(0), triangles, [&](std::size_t t) {
        first[t + 1] = std::uint32_t(files(t, 0)) + std::uint32_t(files(t, 1)) + std::uint32_t(files(t, 2));
    });
    for (std::size_t t = 0; t < triangles; ++t) first[t + 1] += first[t];
    topology.edges.resize(first[triangles]);
    tbb::parallel_for(std::size_t(0), triangles, [&](std::size_t t) {
        const glm::uvec3& tri = mesh.triangles[t];
        std::uint32_t at = first[t];
        for (std::uint32_t k = 0; k < 3; ++k) {
            if (!files(t, k)) continue;
            const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
            topology.edges[at++] = WeldedEdge{weld[a], weld[b], a, b, std::uint32_t(t), adjacency.across[t][k],
                                              bool((adjacency.smoothAcross[t] >> k) & 1u)};
        }
    });
    return topology;
}

struct KindEdge {
    std::uint32_t weldA, weldB;
    glm::dvec3 a, b;
};

// Chains edges of one kind through welded vertices where exactly two of them meet: first the chains
// that start at an end (a vertex of another degree), then the loops left over.
void chainEdges(const std::vector<KindEdge>& edges, StrokeKind kind, std::uint32_t object, std::vector<EdgeChain>& out) {
    const std::size_t n = edges.size();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ends;  // (welded vertex, edge), sorted
    ends.reserve(2 * n);
    for (std::uint32_t e = 0; e < n; ++e) ends.push_back({edges[e].weldA, e}), ends.push_back({edges[e].weldB, e});
    std::sort(ends.begin(), ends.end());
    auto range = [&ends](std::uint32_t vertex) {
        return std::equal_range(ends.begin(), ends.end(), std::make_pair(vertex, 0u),
                                [](const auto& x, const auto& y) { return x.first < y.first; });
    };
    std::vector<bool> used(n, false);
    auto walk = [&](std::uint32_t first, std::uint32_t from) {
        EdgeChain chain{kind, object, {}, false};
        std::uint32_t edge = first, at = from;
        chain.points.push_back(edges[edge].weldA == at ? edges[edge].a : edges[edge].b);
        for (;;) {
            used[edge] = true;
            const bool forward = edges[edge].weldA == at;
            at = forward ? edges[edge].weldB : edges[edge].weldA;
            const auto [lo, hi] = range(at);
            if (at == from && hi - lo == 2) {
                chain.closed = true;  // back at the start of a loop: the first point closes it
                break;
            }
            chain.points.push_back(forward ? edges[edge].b : edges[edge].a);
            if (hi - lo != 2) break;
            const std::uint32_t next = lo->second == edge ? (lo + 1)->second : lo->second;
            if (used[next]) break;
            edge = next;
        }
        out.push_back(std::move(chain));
    };
    for (std::uint32_t e = 0; e < n; ++e) {
        for (const std::uint32_t end : {edges[e].weldA, edges[e].weldB}) {
            if (used[e]) break;
            const auto [lo, hi] = range(end);
            if (hi - lo != 2) walk(e, end);
        }
    }
    for (std::uint32_t e = 0; e < n; ++e)
        if (!used[e]) walk(e, edges[e].weldA);
}

}  // namespace

CameraFacing CameraFacing::of(const Camera& camera, int width, int height) {
    const glm::dmat4 view(camera.view());
    const glm::dmat4 projection(camera.projection(width, height));
    const glm::dmat4 toWorld = glm::inverse(view);
    CameraFacing facing;
    facing.perspective = projection[3][3] == 0.0;  // a parallel projection keeps w = 1
    facing.eye = glm::dvec3(toWorld[3]);
    facing.direction = -glm::normalize(glm::dvec3(toWorld[2]));
    return facing;
}

unsigned strokeKindsDrawn(const LineStyle& style) {
    if (!style.enabled) return 0;
    unsigned kinds = 0;
    if (style.kinds & (kLineOutline | kLineDepth)) kinds |= 1u << unsigned(StrokeKind::Contour);
    if (style.kinds & kLineOutline) kinds |= 1u << unsigned(StrokeKind::Border);
    if (style.kinds & kLineCrease) kinds |= 1u << unsigned(StrokeKind::Crease);
    if (style.kinds & kLineMaterial) kinds |= 1u << unsigned(StrokeKind::Material);
    return kinds;
}

std::vector<EdgeChain> meshEdgeChains(const Scene& scene, const TraceScene::Impl& traced, const CameraFacing& facing,
                                      std::size_t& edgeCount) {
    std::map<const TriangleMesh*, MeshTopology> topologies;  // a mesh several objects share, once
    std::vector<EdgeChain> chains;
    for (std::uint32_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const LineStyle& style = object.lines ? *object.lines : scene.lines;
        const unsigned kinds = strokeKindsDrawn(style);
        if (!kinds || !object.mesh || object.mesh->triangles.empty()) continue;
        const TriangleMesh& mesh = *object.mesh;
        auto found = topologies.find(&mesh);
        if (found == topologies.end()) found = topologies.emplace(&mesh, topologyOf(mesh, traced.adjacency(mesh))).first;
        const MeshTopology& topology = found->second;

        const glm::dmat4 model(object.model);
        std::vector<glm::dvec3> world(mesh.positions.size());
        tbb::parallel_for(std::size_t(0), world.size(),
                          [&](std::size_t v) { world[v] = glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0)); });
        std::vector<glm::dvec3> normal(mesh.triangles.size());
        std::vector<std::uint8_t> front(mesh.triangles.size());
        tbb::parallel_for(std::size_t(0), normal.size(), [&](std::size_t t) {
            const glm::uvec3& tri = mesh.triangles[t];
            normal[t] = glm::cross(world[tri[1]] - world[tri[0]], world[tri[2]] - world[tri[0]]);
            front[t] = facing.front(normal[t], world[tri[0]]);
        });
        const double cosCrease = std::cos(double(style.creaseAngle) * 3.14159265358979323846 / 180.0);
        std::vector<std::uint8_t> kindOf(topology.edges.size(), 0xff);
        tbb::parallel_for(std::size_t(0), topology.edges.size(), [&](std::size_t i) {
            const WeldedEdge& e = topology.edges[i];
            auto drawn = [kinds](StrokeKind k) { return (kinds >> unsigned(k)) & 1u; };
            if (e.t1 == kNoTriangle) {
                if (drawn(StrokeKind::Border)) kindOf[i] = std::uint8_t(StrokeKind::Border);
            } else if (front[e.t0] != front[e.t1]) {
                if (drawn(StrokeKind::Contour)) kindOf[i] = std::uint8_t(StrokeKind::Contour);
            } else if (mesh.slotOf(e.t0) != mesh.slotOf(e.t1) && drawn(StrokeKind::Material)) {
                kindOf[i] = std::uint8_t(StrokeKind::Material);
            } else if (!e.smooth && drawn(StrokeKind::Crease)) {
                const glm::dvec3 &a = normal[e.t0], &b = normal[e.t1];
                if (glm::dot(a, b) < cosCrease * glm::length(a) * glm::length(b)) kindOf[i] = std::uint8_t(StrokeKind::Crease);
            }
        });
        for (int k = 0; k < kStrokeKindCount; ++k) {
            std::vector<KindEdge> ofKind;
            for (std::size_t i = 0; i < topology.edges.size(); ++i) {
                if (kindOf[i] != k) continue;
                const WeldedEdge& e = topology.edges[i];
                ofKind.push_back(KindEdge{e.weldA, e.weldB, world[e.vertexA], world[e.vertexB]});
            }
            edgeCount += ofKind.size();
            chainEdges(ofKind, StrokeKind(k), o, chains);
        }
    }
    return chains;
}

}  // namespace celray
