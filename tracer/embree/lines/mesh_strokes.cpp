#include "tracer/embree/lines/mesh_strokes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>


namespace celray {

namespace {

// A drawn edge as the classification files it: its kind and the vertices at its two ends.
struct DrawnEdge {
    std::uint8_t kind;
    std::uint32_t vertexA, vertexB;
};

// A position's bits, with -0 read as 0 so the two weld together (as weldByPosition does).
std::array<std::uint32_t, 3> positionKey(const glm::vec3& p) {
    std::array<std::uint32_t, 3> key{};
    for (int c = 0; c < 3; ++c) {
        const float v = p[c] == 0.0f ? 0.0f : p[c];
        std::memcpy(&key[std::size_t(c)], &v, sizeof(float));
    }
    return key;
}

// Welded ids for the end points of the drawn edges only (a small part of a big mesh's vertices),
// exactly by position, in a fixed order.
std::vector<std::uint32_t> weldEnds(const TriangleMesh& mesh, const std::vector<DrawnEdge>& edges) {
    std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> ends(2 * edges.size());  // (position, end)
    for (std::size_t e = 0; e < edges.size(); ++e) {
        ends[2 * e] = {positionKey(mesh.positions[edges[e].vertexA]), std::uint32_t(2 * e)};
        ends[2 * e + 1] = {positionKey(mesh.positions[edges[e].vertexB]), std::uint32_t(2 * e + 1)};
    }
    std::sort(ends.begin(), ends.end());
    std::vector<std::uint32_t> weld(ends.size());
    std::uint32_t id = 0;
    for (std::size_t i = 0; i < ends.size(); ++i) {
        if (i > 0 && ends[i].first != ends[i - 1].first) ++id;
        weld[ends[i].second] = id;
    }
    return weld;
}

struct KindEdge {
    std::uint32_t weldA, weldB;
    glm::dvec3 a, b;
};

// Chains edges of one kind through welded vertices where exactly two of them meet: first the chains
// that start at an end (a vertex of another degree), then the loops left over.
void chainEdges(const std::vector<KindEdge>& edges, StrokeKind kind, std::uint32_t object, std::vector<EdgeChain>& out) {
    const std::size_t n = edges.size();
    // The edges at each welded vertex (the ids are dense: weldEnds numbers them from 0).
    std::uint32_t vertices = 0;
    for (const KindEdge& e : edges) vertices = std::max({vertices, e.weldA + 1, e.weldB + 1});
    std::vector<std::uint32_t> start(vertices + 1, 0), incident(2 * n);
    for (const KindEdge& e : edges) ++start[e.weldA + 1], ++start[e.weldB + 1];
    for (std::uint32_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t e = 0; e < n; ++e) incident[fill[edges[e].weldA]++] = e, incident[fill[edges[e].weldB]++] = e;
    }
    auto degree = [&start](std::uint32_t vertex) { return start[vertex + 1] - start[vertex]; };
    std::vector<bool> used(n, false);
    auto walk = [&](std::uint32_t first, std::uint32_t from) {
        EdgeChain chain{kind, object, {}, false};
        std::uint32_t edge = first, at = from;
        chain.points.push_back(edges[edge].weldA == at ? edges[edge].a : edges[edge].b);
        for (;;) {
            used[edge] = true;
            const bool forward = edges[edge].weldA == at;
            at = forward ? edges[edge].weldB : edges[edge].weldA;
            if (at == from && degree(at) == 2) {
                chain.closed = true;  // back at the start of a loop: the first point closes it
                break;
            }
            chain.points.push_back(forward ? edges[edge].b : edges[edge].a);
            if (degree(at) != 2) break;
            const std::uint32_t next = incident[start[at]] == edge ? incident[start[at] + 1] : incident[start[at]];
            if (used[next]) break;
            edge = next;
        }
        out.push_back(std::move(chain));
    };
    for (std::uint32_t e = 0; e < n; ++e) {
        for (const std::uint32_t end : {edges[e].weldA, edges[e].weldB}) {
            if (used[e]) break;
            if (degree(end) != 2) walk(e, end);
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
    if (style.kinds & (kLineOutline | kLineDepth | kLineContour)) kinds |= 1u << unsigned(StrokeKind::Contour);
    if (style.kinds & kLineOutline) kinds |= 1u << unsigned(StrokeKind::Border);
    if (style.kinds & kLineCrease) kinds |= 1u << unsigned(StrokeKind::Crease);
    if (style.kinds & kLineMaterial) kinds |= 1u << unsigned(StrokeKind::Material);
    return kinds;
}

std::vector<EdgeChain> meshEdgeChains(const Scene& scene, const TraceScene::Impl& traced, const CameraFacing& facing,
                                      std::size_t& edgeCount) {
    std::vector<EdgeChain> chains;
    for (std::uint32_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const LineStyle& style = object.lines ? *object.lines : scene.lines;
        const unsigned kinds = strokeKindsDrawn(style);
        if (!kinds || !object.mesh || object.mesh->triangles.empty()) continue;
        const TriangleMesh& mesh = *object.mesh;
        const TriangleAdjacency& adjacency = traced.adjacency(mesh);
        const std::size_t triangles = mesh.triangles.size();

        const glm::dmat4 model(object.model);
        auto world = [&](std::uint32_t v) { return glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0)); };
        auto faceNormal = [&](std::size_t t) {
            const glm::uvec3& tri = mesh.triangles[t];
            const glm::dvec3 p0 = world(tri[0]);
            return std::pair{glm::cross(world(tri[1]) - p0, world(tri[2]) - p0), p0};
        };
        std::vector<std::uint8_t> front(triangles);
        tbb::parallel_for(std::size_t(0), triangles, [&](std::size_t t) {
            const auto [normal, point] = faceNormal(t);
            front[t] = facing.front(normal, point);
        });
        const double cosCrease = std::cos(double(style.creaseAngle) * 3.14159265358979323846 / 180.0);
        auto drawn = [kinds](StrokeKind k) { return (kinds >> unsigned(k)) & 1u; };
        // The kind edge k of triangle t is drawn as, or none. An edge between two triangles is
        // classified once, from the lower-numbered one; a border from its triangle.
        auto kindOf = [&](std::size_t t, std::uint32_t k) -> int {
            const glm::uvec3& tri = mesh.triangles[t];
            if (mesh.positions[tri[k]] == mesh.positions[tri[(k + 1) % 3]]) return -1;
            const std::uint32_t other = adjacency.across[t][k];
            if (other == kNoTriangle) return drawn(StrokeKind::Border) ? int(StrokeKind::Border) : -1;
            if (other < t) return -1;
            if (front[t] != front[other]) return drawn(StrokeKind::Contour) ? int(StrokeKind::Contour) : -1;
            if (mesh.slotOf(t) != mesh.slotOf(other) && drawn(StrokeKind::Material)) return int(StrokeKind::Material);
            if (!drawn(StrokeKind::Crease) || ((adjacency.smoothAcross[t] >> k) & 1u)) return -1;
            const glm::dvec3 a = faceNormal(t).first, b = faceNormal(other).first;
            return glm::dot(a, b) < cosCrease * glm::length(a) * glm::length(b) ? int(StrokeKind::Crease) : -1;
        };
        // Counted per triangle in parallel, then filed in triangle order: the same list for any thread count.
        std::vector<std::uint32_t> first(triangles + 1, 0);
        tbb::parallel_for(std::size_t(0), triangles, [&](std::size_t t) {
            first[t + 1] = std::uint32_t(kindOf(t, 0) >= 0) + std::uint32_t(kindOf(t, 1) >= 0) + std::uint32_t(kindOf(t, 2) >= 0);
        });
        for (std::size_t t = 0; t < triangles; ++t) first[t + 1] += first[t];
        std::vector<DrawnEdge> edges(first[triangles]);
        tbb::parallel_for(std::size_t(0), triangles, [&](std::size_t t) {
            std::uint32_t at = first[t];
            if (at == first[t + 1]) return;
            const glm::uvec3& tri = mesh.triangles[t];
            for (std::uint32_t k = 0; k < 3; ++k) {
                const int kind = kindOf(t, k);
                if (kind >= 0) edges[at++] = DrawnEdge{std::uint8_t(kind), tri[k], tri[(k + 1) % 3]};
            }
        });
        edgeCount += edges.size();
        const std::vector<std::uint32_t> weld = weldEnds(mesh, edges);
        for (int k = 0; k < kStrokeKindCount; ++k) {
            std::vector<KindEdge> ofKind;
            for (std::size_t e = 0; e < edges.size(); ++e)
                if (edges[e].kind == k)
                    ofKind.push_back(KindEdge{weld[2 * e], weld[2 * e + 1], world(edges[e].vertexA), world(edges[e].vertexB)});
            chainEdges(ofKind, StrokeKind(k), o, chains);
        }
    }
    return chains;
}

}  // namespace celray
