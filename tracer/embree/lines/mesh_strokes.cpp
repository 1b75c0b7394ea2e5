#include "tracer/embree/lines/mesh_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace celray {

namespace {

// One edge of a mesh welded by position: its welded end points, a vertex of each end (for the
// position), the triangle on each side (t1 = kBorder: none) and whether the shading is smooth across.
constexpr std::uint32_t kBorder = 0xffffffffu;
struct WeldedEdge {
    std::uint32_t weldA, weldB;
    std::uint32_t vertexA, vertexB;
    std::uint32_t t0, t1;
    bool smooth;
};

struct MeshTopology {
    std::vector<std::uint32_t> weld;  // per vertex: the index of its position among the distinct ones
    std::vector<WeldedEdge> edges;    // sorted by welded end points
};

// A position's bits, with -0 read as 0 so the two weld together.
std::uint32_t positionBits(float value) {
    if (value == 0.0f) value = 0.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

std::vector<std::uint32_t> weldByPosition(const TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    auto key = [&mesh](std::uint32_t v) {
        const glm::vec3& p = mesh.positions[v];
        return std::array<std::uint32_t, 4>{positionBits(p.x), positionBits(p.y), positionBits(p.z), v};
    };
    // The vertex index breaks ties, so the order (and every id) is the same for any thread count.
    tbb::parallel_sort(order.begin(), order.end(), [&key](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    std::vector<std::uint32_t> weld(n);
    std::uint32_t id = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0 && mesh.positions[order[i]] != mesh.positions[order[i - 1]]) ++id;
        weld[order[i]] = id;
    }
    return weld;
}

struct HalfEdge {
    std::uint64_t key;  // (low weld << 32) | high weld
    std::uint32_t triangle, corner;
    bool operator<(const HalfEdge& o) const {
        return key != o.key ? key < o.key : triangle != o.triangle ? triangle < o.triangle : corner < o.corner;
    }
};

bool sameNormal(const TriangleMesh& mesh, std::uint32_t a, std::uint32_t b) {
    return a == b || (a < mesh.normals.size() && b < mesh.normals.size() && mesh.normals[a] == mesh.normals[b]);
}

MeshTopology topologyOf(const TriangleMesh& mesh) {
    MeshTopology topology;
    topology.weld = weldByPosition(mesh);
    const std::vector<std::uint32_t>& weld = topology.weld;
    const std::size_t triangles = mesh.triangles.size();
    std::vector<HalfEdge> half(triangles * 3);
    tbb::parallel_for(std::size_t(0), triangles, [&](std::size_t t) {
        const glm::uvec3& tri = mesh.triangles[t];
        for (std::uint32_t k = 0; k < 3; ++k) {
            std::uint64_t a = weld[tri[k]], b = weld[tri[(k + 1) % 3]];
            if (a > b) std::swap(a, b);
            half[t * 3 + k] = HalfEdge{(a << 32) | b, std::uint32_t(t), k};
        }
    });
    tbb::parallel_sort(half.begin(), half.end());
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i + 1;
        while (j < half.size() && half[j].key == half[i].key) ++j;
        const HalfEdge& h = half[i];
        const glm::uvec3& tri = mesh.triangles[h.triangle];
        WeldedEdge edge{weld[tri[h.corner]], weld[tri[(h.corner + 1) % 3]], tri[h.corner], tri[(h.corner + 1) % 3],
                        h.triangle, kBorder, false};
        if (edge.weldA != edge.weldB) {
            if (j - i == 2) {
                // The same welded corners on the other triangle, in its own order.
                const HalfEdge& o = half[i + 1];
                const glm::uvec3& other = mesh.triangles[o.triangle];
                std::uint32_t oa = other[o.corner], ob = other[(o.corner + 1) % 3];
                if (weld[oa] != edge.weldA) std::swap(oa, ob);
                edge.t1 = o.triangle;
                edge.smooth = sameNormal(mesh, edge.vertexA, oa) && sameNormal(mesh, edge.vertexB, ob);
            }
            // One triangle: a border; more than two: a non-manifold edge, drawn as a border too.
            topology.edges.push_back(edge);
        }
        i = j;
    }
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

std::vector<EdgeChain> meshEdgeChains(const Scene& scene, const CameraFacing& facing, std::size_t& edgeCount) {
    std::map<const TriangleMesh*, MeshTopology> topologies;  // a mesh several objects share, once
    std::vector<EdgeChain> chains;
    for (std::uint32_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const LineStyle& style = object.lines ? *object.lines : scene.lines;
        const unsigned kinds = strokeKindsDrawn(style);
        if (!kinds || !object.mesh || object.mesh->triangles.empty()) continue;
        const TriangleMesh& mesh = *object.mesh;
        auto found = topologies.find(&mesh);
        if (found == topologies.end()) found = topologies.emplace(&mesh, topologyOf(mesh)).first;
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
            if (e.t1 == kBorder) {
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
