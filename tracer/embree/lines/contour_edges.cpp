#include "tracer/embree/lines/contour_edges.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace celray {

namespace {

constexpr int kTile = 8;                       // pixels
constexpr std::size_t kChunk = std::size_t(1) << 14;  // triangles: fixed chunks keep the edge order for any thread count

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// The corner of triangle u at neither end of the edge (its positions pa, pb); -1 if none.
int oppositeCorner(const TriangleMesh& mesh, const glm::uvec3& u, const glm::vec3& pa, const glm::vec3& pb) {
    for (int c = 0; c < 3; ++c) {
        const glm::vec3& p = mesh.positions[u[c]];
        if (p != pa && p != pb) return c;
    }
    return -1;
}

constexpr std::uint32_t kBorder = 0xffffffffu;  // JoinedEdge::p of an edge with no triangle across

// A joined edge of a mesh, once, from its lower triangle (a border from its one triangle): its
// ends, the far corner of that triangle and the far corner of the one across. A property of the mesh and its adjacency alone,
// so instances of one mesh share the list (at 100k instances of a 9k-triangle sphere, finding
// them again per instance was most of the contour's cost).
struct JoinedEdge {
    std::uint32_t a, b, o, p;  // p = kBorder: no triangle across (an open mesh's border, a non-manifold edge)
    std::uint32_t triangle;  // the lower triangle: its slot picks the edge's style
};

std::vector<JoinedEdge> joinedEdges(const TriangleMesh& mesh, const TriangleAdjacency& adjacency) {
    const std::size_t chunks = (mesh.triangleCount() + kChunk - 1) / kChunk;
    std::vector<std::vector<JoinedEdge>> found(chunks);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t chunk) {
        const std::size_t end = std::min(mesh.triangleCount(), (chunk + 1) * kChunk);
        for (std::size_t t = chunk * kChunk; t != end; ++t) {
            const glm::uvec3& tri = mesh.triangles[t];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t u = adjacency.across[t][std::size_t(k)];
                const std::uint32_t ia = tri[k], ib = tri[(k + 1) % 3], io = tri[(k + 2) % 3];
                if (u == kNoTriangle) {  // a border: the surface ends here (an edge of no length ends nothing)
                    if (mesh.positions[ia] != mesh.positions[ib]) found[chunk].push_back({ia, ib, io, kBorder, std::uint32_t(t)});
                    continue;
                }
                if (u < t) continue;  // each joined edge once, from its lower triangle
                const int opposite = oppositeCorner(mesh, mesh.triangles[u], mesh.positions[ia], mesh.positions[ib]);
                if (opposite >= 0) found[chunk].push_back({ia, ib, io, mesh.triangles[u][opposite], std::uint32_t(t)});
            }
        }
    });
    std::vector<JoinedEdge> edges;
    for (const std::vector<JoinedEdge>& part : found) edges.insert(edges.end(), part.begin(), part.end());
    return edges;
}

}  // namespace

ContourEdges::ContourEdges(const TraceScene::Impl& traced, const LineFeatures& features, int width, int height)
    : features_(features) {
    const RayCamera& camera = features.camera();
    const glm::dmat4 viewProjection = glm::dmat4(camera.projection()) * glm::dmat4(camera.view());
    const std::size_t objects = std::min<std::size_t>(features.objectCount(), traced.meshes.size());
    objectHas_.assign(features.objectCount(), 0);
    std::map<std::pair<const TriangleMesh*, const TriangleAdjacency*>, std::vector<JoinedEdge>> joinedOf;
    std::vector<const std::vector<JoinedEdge>*> joined(objects, nullptr);
    for (std::uint32_t object = 0; object < objects; ++object) {
        const TriangleAdjacency* adjacency = features.adjacency(object);
        if (!features.objectDraws(object, kLineContour) || !adjacency) continue;
        const TriangleMesh* mesh = traced.meshes[object];
        auto it = joinedOf.find({mesh, adjacency});
        if (it == joinedOf.end()) it = joinedOf.emplace(std::make_pair(mesh, adjacency), joinedEdges(*mesh, *adjacency)).first;
        joined[object] = &it->second;
    }

    // One object's contour edges, in the order of its joined edges: each vertex in the image
    // once (pixel position and clip w; w <= 0: behind the eye), then each edge whose two faces lie
    // on one side of it in the image. `parallel` splits a large mesh's work in fixed chunks.
    auto contourOf = [&](std::uint32_t object, std::vector<Edge>& out, std::vector<glm::dvec3>& image, bool parallel) {
        const TriangleMesh& mesh = *traced.meshes[object];
        const std::vector<JoinedEdge>& edges = *joined[object];
        const glm::mat4& model = traced.models[object];
        const glm::dmat4 toClip = viewProjection * glm::dmat4(model);
        image.resize(mesh.vertexCount());
        auto project = [&](std::size_t begin, std::size_t end) {
            for (std::size_t v = begin; v != end; ++v) {
                const glm::dvec4 c = toClip * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
                const double w = c.w > 0.0 ? c.w : 0.0;
                image[v] = w > 0.0 ? glm::dvec3((c.x / w + 1.0) * 0.5 * width, (1.0 - c.y / w) * 0.5 * height, w) : glm::dvec3(0.0);
            }
        };
        auto test = [&](std::size_t begin, std::size_t end, std::vector<Edge>& into) {
            for (std::size_t i = begin; i != end; ++i) {
                const JoinedEdge& e = edges[i];
                const glm::dvec3 &a = image[e.a], &b = image[e.b];
                if (a.z <= 0.0 || b.z <= 0.0) continue;
                if (e.p != kBorder) {
                    // Both faces on one side of the edge in the image: the surface turns back here,
                    // whichever way either face is wound.
                    const glm::dvec3 &o = image[e.o], &p = image[e.p];
                    if (o.z <= 0.0 || p.z <= 0.0) continue;
                    const glm::dvec2 ab = glm::dvec2(b) - glm::dvec2(a);
                    const double sideO = cross2(ab, glm::dvec2(o) - glm::dvec2(a)), sideP = cross2(ab, glm::dvec2(p) - glm::dvec2(a));
                    if (!(sideO * sideP > 0.0)) continue;
                }
                // The style of the edge's first face's slot (the faces of a contour share one as a rule).
                const std::uint32_t style = features.styleId(object, features.material(object, e.triangle));
                if (!(features.style(style).enabled && (features.style(style).kinds & kLineContour))) continue;
                into.push_back({glm::dvec2(a), glm::dvec2(b), a.z, b.z, glm::dvec3(model * glm::vec4(mesh.positions[e.a], 1.0f)),
                                glm::dvec3(model * glm::vec4(mesh.positions[e.b], 1.0f)), object, style, e.p == kBorder});
            }
        };
        if (!parallel) {
            project(0, mesh.vertexCount());
            test(0, edges.size(), out);
            return;
        }
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.vertexCount(), 1 << 14),
                          [&](const auto& range) { project(range.begin(), range.end()); });
        const std::size_t chunks = (edges.size() + kChunk - 1) / kChunk;
        std::vector<std::vector<Edge>> found(chunks);
        tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t chunk) { test(chunk * kChunk, std::min(edges.size(), (chunk + 1) * kChunk), found[chunk]); });
        for (const std::vector<Edge>& part : found) out.insert(out.end(), part.begin(), part.end());
    };
    // Large meshes one at a time, each in parallel; the many small ones (instances) in parallel
    // with each other. Either way every object's edges are its own list, joined in object order.
    std::vector<std::vector<Edge>> perObject(objects);
    std::vector<std::uint32_t> small;
    std::vector<glm::dvec3> image;
    for (std::uint32_t object = 0; object < objects; ++object) {
        if (!joined[object]) continue;
        if (joined[object]->size() > kChunk)
            contourOf(object, perObject[object], image, true);
        else
            small.push_back(object);
    }
    tbb::enumerable_thread_specific<std::vector<glm::dvec3>> images;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, small.size(), 64), [&](const auto& range) {
        std::vector<glm::dvec3>& local = images.local();
        for (std::size_t i = range.begin(); i != range.end(); ++i) contourOf(small[i], perObject[small[i]], local, false);
    });
    std::size_t total = 0;
    for (const std::vector<Edge>& edges : perObject) total += edges.size();
    edges_.reserve(total);  // one allocation: growing a vector of a million edges copied it many times over
    for (std::vector<Edge>& edges : perObject) {
        edges_.insert(edges_.end(), edges.begin(), edges.end());
        std::vector<Edge>().swap(edges);
    }

    // Filed by tile: each edge in every tile its box, one pixel wider, touches, so a grid point
    // within a pixel of a crossing finds the edge in its own tile.
    tilesX_ = (width + kTile - 1) / kTile, tilesY_ = (height + kTile - 1) / kTile;
    const std::size_t tiles = std::size_t(tilesX_) * std::size_t(tilesY_);
    tileStart_.assign(tiles + 1, 0);
    auto eachTile = [&](const Edge& e, auto visit) {
        const double x0 = std::min(e.a.x, e.b.x) - 1.0, x1 = std::max(e.a.x, e.b.x) + 1.0;
        const double y0 = std::min(e.a.y, e.b.y) - 1.0, y1 = std::max(e.a.y, e.b.y) + 1.0;
        if (x1 < 0.0 || y1 < 0.0 || x0 > width || y0 > height) return;
        const int tx0 = std::max(0, int(x0 / kTile)), tx1 = std::min(tilesX_ - 1, int(x1 / kTile));
        const int ty0 = std::max(0, int(y0 / kTile)), ty1 = std::min(tilesY_ - 1, int(y1 / kTile));
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx) visit(std::size_t(ty) * std::size_t(tilesX_) + std::size_t(tx));
    };
    for (const Edge& e : edges_) eachTile(e, [&](std::size_t k) { ++tileStart_[k + 1]; });
    for (std::size_t k = 0; k < tiles; ++k) tileStart_[k + 1] += tileStart_[k];
    tileEdges_.resize(tileStart_[tiles]);
    std::vector<std::uint32_t> next(tileStart_.begin(), tileStart_.end() - 1);
    for (std::size_t i = 0; i < edges_.size(); ++i) {
        eachTile(edges_[i], [&](std::size_t k) { tileEdges_[next[k]++] = std::uint32_t(i); });
        objectHas_[edges_[i].object] = 1;
    }
}

int ContourEdges::tile(glm::dvec2 p) const {
    const int tx = std::clamp(int(std::floor(p.x / kTile)), 0, tilesX_ - 1), ty = std::clamp(int(std::floor(p.y / kTile)), 0, tilesY_ - 1);
    return ty * tilesX_ + tx;
}

bool ContourEdges::near(glm::dvec2 p, std::uint32_t object) const {
    if (object == kNoHit || object >= objectHas_.size() || !objectHas_[object]) return false;
    const int k = tile(p);
    return tileStart_[std::size_t(k) + 1] > tileStart_[std::size_t(k)];
}

bool ContourEdges::crossing(glm::dvec2 p, glm::dvec2 q, const LineHit& hitA, const LineHit& hitB, double& t, std::uint32_t& owner,
                            std::size_t& rays) const {
    const std::uint32_t a = hitA.object, b = hitB.object;
    // The farther of the two points, in its ray's units (the background: beyond everything).
    const double farther = std::max(a == kNoHit ? HUGE_VAL : double(hitA.t), b == kNoHit ? HUGE_VAL : double(hitB.t));
    struct Candidate {
        double rayT, s, tolerance;
        std::uint32_t edge;
    };
    Candidate candidates[8];
    int n = 0;
    const std::size_t k = std::size_t(tile(p));
    const glm::dvec2 d = q - p;
    const double imageHeight = features_.imageHeight();
    for (std::uint32_t i = tileStart_[k]; i != tileStart_[k + 1]; ++i) {
        const Edge& e = edges_[tileEdges_[i]];
        if (e.object != a && e.object != b) continue;
        const glm::dvec2 ed = e.b - e.a;
        const double denominator = cross2(d, ed);
        if (denominator == 0.0) continue;
        const double s = cross2(e.a - p, ed) / denominator, r = cross2(e.a - p, d) / denominator;
        if (!(s >= 0.0 && s <= 1.0 && r >= 0.0 && r <= 1.0)) continue;
        // The world point of the edge that projects there (perspective-correct along the edge).
        const double lambda = (r / e.wb) / ((1.0 - r) / e.wa + r / e.wb);
        const glm::dvec3 x = e.worldA + (e.worldB - e.worldA) * lambda;
        const glm::dvec2 c = p + d * s;
        const PrimaryRay ray = features_.camera().ray(c.x, imageHeight - c.y);
        const glm::dvec3 origin(ray.origin), direction(ray.direction);
        const double lengthSquared = glm::dot(direction, direction);
        const double rayT = glm::dot(x - origin, direction) / lengthSquared;
        // What lies closer than this in front of the edge's point is the surface around it (the
        // ray may meet either face at the edge, or a neighbour on the fold), not an occluder.
        const double edgeLength = glm::length(e.worldB - e.worldA) / std::sqrt(lengthSquared);
        const double tolerance = 1e-4 * glm::length(x - origin) / std::sqrt(lengthSquared) + 0.1 * edgeLength;
        // A fold hides the surface behind it: a point past the edge lies farther than the edge by
        // more than the edge's own length. Where it does not, the faces turn back and forth across
        // a nearly grazing smooth surface (a mesh's contour edges zigzag there) and hide nothing
        // a line should mark; such dashes came and went from frame to frame. A border has no such
        // zigzag: the surface ends there, so whatever lies past it at all is hidden by it (a flap
        // or a tuft close in front of the body; the edge's length dropped most of those).
        const double margin = e.border ? 0.0 : edgeLength;
        if (!(farther > rayT + margin)) continue;
        const Candidate candidate{rayT, s, tolerance, tileEdges_[i]};
        if (n < 8) {
            candidates[n++] = candidate;
        } else {  // keep the eight nearest the eye
            int farthest = 0;
            for (int j = 1; j < 8; ++j)
                if (candidates[j].rayT > candidates[farthest].rayT) farthest = j;
            if (candidate.rayT < candidates[farthest].rayT) candidates[farthest] = candidate;
        }
    }
    std::sort(candidates, candidates + n, [](const Candidate& x, const Candidate& y) { return x.rayT != y.rayT ? x.rayT < y.rayT : x.edge < y.edge; });
    for (int j = 0; j < n; ++j) {
        const glm::dvec2 c = p + d * candidates[j].s;
        const LineHit hit = features_.traceHit(c.x, c.y);
        ++rays;
        if (hit.object == kNoHit || double(hit.t) >= candidates[j].rayT - candidates[j].tolerance) {
            t = candidates[j].s;
            owner = edges_[candidates[j].edge].style;
            return true;
        }
    }
    return false;
}

}  // namespace celray
