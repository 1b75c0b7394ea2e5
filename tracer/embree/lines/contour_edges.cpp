#include "tracer/embree/lines/contour_edges.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/gtc/matrix_access.hpp>

namespace celray {

namespace {

constexpr int kTile = 8;                       // pixels
constexpr double kFoldMarginPixels = 8.0;      // the most a fold's surface behind must lie past it, in pixels
constexpr std::size_t kChunk = std::size_t(1) << 14;  // triangles: fixed chunks keep the edge order for any thread count

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// The centre of projection of a camera whose clip transform is `toClip`, in the space toClip maps
// from: the point every image ray passes through (w = 1 after scaling) or, for a parallel camera,
// the direction towards the eye (w = 0). It is the generalised cross product of toClip's x, y and w
// rows, so that for any face through x with normal n, n . (c.xyz - c.w x) has the sign of that
// face's orientation in the image, as the contour test sees it (up to one sign for every face).
glm::dvec4 centreOfProjection(const glm::dmat4& toClip) {
    const glm::dvec4 r0 = glm::row(toClip, 0), r1 = glm::row(toClip, 1), r3 = glm::row(toClip, 3);
    auto minor = [&](int i, int j, int k) {
        return glm::determinant(glm::dmat3(glm::dvec3(r0[i], r1[i], r3[i]), glm::dvec3(r0[j], r1[j], r3[j]), glm::dvec3(r0[k], r1[k], r3[k])));
    };
    return glm::dvec4(minor(1, 2, 3), -minor(0, 2, 3), minor(0, 1, 3), -minor(0, 1, 2));
}

// Whether the interval [lo, hi] of pixel coordinates holds a grid line, (n + 0.5) / quality for an
// integer n, or comes within kGridMargin of one. A contour edge is only ever tested against the
// segment between two neighbouring grid points (a row's segments lie on the lines y = (j + 0.5) /
// quality, a column's on x = (i + 0.5) / quality), so an edge whose box holds neither kind of line
// cannot cross any: the crossing test's exact intersection (axis-aligned segments, so its
// parameters round by a few units in the last place) never accepts an edge this far away.
constexpr double kGridMargin = 1e-4;  // pixels
bool holdsGridLine(double lo, double hi, int quality) {
    const double q = double(quality);
    const double first = std::ceil((lo - kGridMargin) * q - 0.5);  // the first grid line at or past lo
    return (first + 0.5) / q <= hi + kGridMargin;
}

// Whether an object whose mesh lies in `box` (its own space) may have an edge the pass keeps: false
// when all of it lies in front of the eye and its image (the box's projected corners bound it)
// lies off the image by more than the tiles' one-pixel reach, or holds no grid line either way
// (a small object between grid points). Its edges would all be dropped one by one.
bool mayKeepEdges(const glm::dmat4& toClip, const std::array<glm::vec3, 2>& box, int width, int height, int quality) {
    if (!(box[0].x <= box[1].x)) return false;  // no vertices
    glm::dvec2 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 corner(box[k & 1].x, box[(k >> 1) & 1].y, box[(k >> 2) & 1].z);
        const glm::dvec4 c = toClip * glm::dvec4(corner, 1.0);
        if (!(c.w > 0.0)) return true;  // partly behind the eye: no bound in the image
        const glm::dvec2 p((c.x / c.w + 1.0) * 0.5 * width, (1.0 - c.y / c.w) * 0.5 * height);
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    constexpr double kRounding = 0.01;  // pixels: far above the rounding between this bound and the edges' own projections
    lo -= kRounding, hi += kRounding;
    if (hi.x < -2.0 || hi.y < -2.0 || lo.x > width + 2.0 || lo.y > height + 2.0) return false;
    return holdsGridLine(lo.x, hi.x, quality) || holdsGridLine(lo.y, hi.y, quality);
}

}  // namespace

ContourEdges::ContourEdges(const TraceScene::Impl& traced, const LineFeatures& features, int width, int height, int quality,
                           bool keepAll)
    : traced_(traced), features_(features) {
    const RayCamera& camera = features.camera();
    const glm::dmat4 viewProjection = glm::dmat4(camera.projection()) * glm::dmat4(camera.view());
    const std::size_t objects = std::min<std::size_t>(features.objectCount(), traced.meshes.size());
    objectHas_.assign(features.objectCount(), 0);
    std::vector<const JoinedEdges*> joined(objects, nullptr);
    for (std::uint32_t object = 0; object < objects; ++object)
        if (features.objectDraws(object, kLineContour) && features.adjacency(object)) joined[object] = &traced.joinedEdges(*traced.meshes[object]);

    // One object's contour edges, in the order of its joined edges: each edge whose two faces lie
    // on one side of it in the image, its ends behind the eye (clip w <= 0) left out. The clusters
    // whose faces all face the camera, or all face away, are skipped whole; the ends of the other
    // edges are projected as they are met (each vertex to the same bits every time), which at a
    // few per cent of the edges costs less than projecting every vertex. `parallel` splits a
    // large mesh's work in fixed chunks of clusters.
    auto contourOf = [&](std::uint32_t object, std::vector<Edge>& out, bool parallel) {
        const TriangleMesh& mesh = *traced.meshes[object];
        const JoinedEdges& joinedEdges = *joined[object];
        const std::vector<JoinedEdge>& edges = joinedEdges.edges;
        const glm::mat4& model = traced.models[object];
        const glm::dmat4 toClip = viewProjection * glm::dmat4(model);
        const glm::dvec4 centre = centreOfProjection(toClip);
        auto project = [&](std::uint32_t v) {
            const glm::dvec4 c = toClip * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
            const double w = c.w > 0.0 ? c.w : 0.0;
            return w > 0.0 ? glm::dvec3((c.x / w + 1.0) * 0.5 * width, (1.0 - c.y / w) * 0.5 * height, w) : glm::dvec3(0.0);
        };
        // The edges of the clusters [firstCluster, endCluster) that are contours, with their index.
        auto test = [&](std::size_t firstCluster, std::size_t endCluster, std::vector<std::pair<std::uint32_t, Edge>>& into) {
            for (std::size_t k = firstCluster; k != endCluster; ++k) {
                const JoinedEdgeCluster& cluster = joinedEdges.clusters[k];
                if (!clusterMayHoldContour(cluster, centre)) continue;
                for (std::uint32_t j = cluster.begin; j != cluster.end; ++j) {
                    const std::uint32_t i = joinedEdges.order[j];
                    const JoinedEdge& e = edges[i];
                    if (!edgeMayBeContour(joinedEdges, e, mesh.positions[e.a], centre)) continue;
                    const glm::dvec3 a = project(e.a), b = project(e.b);
                    if (a.z <= 0.0 || b.z <= 0.0) continue;
                    // An edge that crosses no segment between grid points is never asked for (most
                    // of a small object's: tested before the far corners are projected).
                    if (!keepAll && !holdsGridLine(std::min(a.x, b.x), std::max(a.x, b.x), quality) &&
                        !holdsGridLine(std::min(a.y, b.y), std::max(a.y, b.y), quality))
                        continue;
                    const bool border = e.p == kBorderEdge;
                    if (!border) {
                        const glm::dvec3 o = project(e.o), p = project(e.p);
                        if (o.z <= 0.0 || p.z <= 0.0) continue;
                        // Both faces on one side of the edge in the image: the surface turns back
                        // here, whichever way either face is wound.
                        const glm::dvec2 ab = glm::dvec2(b) - glm::dvec2(a);
                        const double sideO = cross2(ab, glm::dvec2(o) - glm::dvec2(a)), sideP = cross2(ab, glm::dvec2(p) - glm::dvec2(a));
                        if (!(sideO * sideP > 0.0)) continue;
                    }
                    // The style of the edge's first face's slot (the faces of a contour share one as a rule).
                    const std::uint32_t style = features.styleId(object, features.material(object, e.triangle));
                    if (!(features.style(style).enabled && (features.style(style).kinds & kLineContour))) continue;
                    Edge edge{glm::dvec2(a), glm::dvec2(b), a.z, b.z, e.a, e.b, object, style, border ? 1u : 0u};
                    into.push_back({i, edge});
                }
            }
        };
        // Found patch by patch, kept in the order of the joined edges (the crossing test breaks ties
        // by that order), so the list is the same for any thread count and any patching.
        std::vector<std::pair<std::uint32_t, Edge>> found;
        const std::size_t clusters = joinedEdges.clusters.size();
        if (!parallel) {
            test(0, clusters, found);
        } else {
            constexpr std::size_t kClustersPerChunk = kChunk / kJoinedEdgeCluster;
            const std::size_t chunks = (clusters + kClustersPerChunk - 1) / kClustersPerChunk;
            std::vector<std::vector<std::pair<std::uint32_t, Edge>>> parts(chunks);
            tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t chunk) {
                test(chunk * kClustersPerChunk, std::min(clusters, (chunk + 1) * kClustersPerChunk), parts[chunk]);
            });
            for (const auto& part : parts) found.insert(found.end(), part.begin(), part.end());
        }
        std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        out.reserve(found.size());
        for (const auto& entry : found) out.push_back(entry.second);
    };
    // Large meshes one at a time, each in parallel; the many small ones (instances) in parallel
    // with each other. Either way every object's edges are its own list, filed in object order.
    std::vector<std::vector<Edge>> perObject(objects);
    std::vector<std::uint32_t> small;
    std::unordered_map<const TriangleMesh*, std::array<glm::vec3, 2>> boxes;  // each small mesh's own box, once
    for (std::uint32_t object = 0; object < objects; ++object) {
        if (!joined[object]) continue;
        if (joined[object]->edges.size() > kChunk) {
            contourOf(object, perObject[object], true);
            continue;
        }
        const TriangleMesh& mesh = *traced.meshes[object];
        auto box = boxes.find(&mesh);
        if (box == boxes.end()) {
            std::array<glm::vec3, 2> bounds{glm::vec3(HUGE_VALF), glm::vec3(-HUGE_VALF)};
            for (const glm::vec3& v : mesh.positions) bounds[0] = glm::min(bounds[0], v), bounds[1] = glm::max(bounds[1], v);
            box = boxes.emplace(&mesh, bounds).first;
        }
        if (!keepAll && !mayKeepEdges(viewProjection * glm::dmat4(traced.models[object]), box->second, width, height, quality)) continue;
        small.push_back(object);
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, small.size(), 64), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) contourOf(small[i], perObject[small[i]], false);
    });

    // Filed by tile, straight from each object's list: each edge in every tile its box, one pixel
    // wider, touches, so a grid point within a pixel of a crossing finds the edge in its own tile.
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
    for (const std::vector<Edge>& edges : perObject) {
        edges_ += edges.size();
        for (const Edge& e : edges) eachTile(e, [&](std::size_t k) { ++tileStart_[k + 1]; });
    }
    for (std::size_t k = 0; k < tiles; ++k) tileStart_[k + 1] += tileStart_[k];
    tileEdges_.resize(tileStart_[tiles]);
    std::vector<std::uint32_t> next(tileStart_.begin(), tileStart_.end() - 1);
    for (std::vector<Edge>& edges : perObject) {
        for (const Edge& e : edges) {
            eachTile(e, [&](std::size_t k) { tileEdges_[next[k]++] = e; });
            objectHas_[e.object] = 1;
        }
        std::vector<Edge>().swap(edges);
    }
}

glm::dvec3 ContourEdges::world(const Edge& e, std::uint32_t vertex) const {
    return glm::dvec3(traced_.models[e.object] * glm::vec4(traced_.meshes[e.object]->positions[vertex], 1.0f));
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
        const Edge& e = tileEdges_[i];
        if (e.object != a && e.object != b) continue;
        const glm::dvec2 ed = e.b - e.a;
        const double denominator = cross2(d, ed);
        if (denominator == 0.0) continue;
        const double s = cross2(e.a - p, ed) / denominator, r = cross2(e.a - p, d) / denominator;
        if (!(s >= 0.0 && s <= 1.0 && r >= 0.0 && r <= 1.0)) continue;
        // The world point of the edge that projects there (perspective-correct along the edge).
        const double lambda = (r / e.wb) / ((1.0 - r) / e.wa + r / e.wb);
        const glm::dvec3 worldA = world(e, e.va), worldB = world(e, e.vb);
        const glm::dvec3 x = worldA + (worldB - worldA) * lambda;
        const glm::dvec2 c = p + d * s;
        const PrimaryRay ray = features_.camera().ray(c.x, imageHeight - c.y);
        const glm::dvec3 origin(ray.origin), direction(ray.direction);
        const double lengthSquared = glm::dot(direction, direction);
        const double rayT = glm::dot(x - origin, direction) / lengthSquared;
        // What lies closer than this in front of the edge's point is the surface around it (the
        // ray may meet either face at the edge, or a neighbour on the fold), not an occluder.
        const double edgeLength = glm::length(worldB - worldA) / std::sqrt(lengthSquared);
        const double tolerance = 1e-4 * glm::length(x - origin) / std::sqrt(lengthSquared) + 0.1 * edgeLength;
        // A fold hides the surface behind it: a point past the edge lies farther than the edge by
        // more than the edge's own length. Where it does not, the faces turn back and forth across
        // a nearly grazing smooth surface (a mesh's contour edges zigzag there) and hide nothing
        // a line should mark; such dashes came and went from frame to frame. The margin is capped
        // at kFoldMarginPixels pixels' width at the edge's depth: a low-poly mesh's long edges
        // otherwise dropped real folds close in front of the body (Wuson's neck and legs), and
        // at 8 px the turntable's ink still changes smoothly (tracer/bench/README.md). A border
        // has no zigzag: the surface ends there, so whatever lies past it at all is hidden by it
        // (a flap or a tuft close in front of the body).
        double margin = 0.0;
        if (!e.border) {
            const PrimaryRay beside = features_.camera().ray(c.x + 1.0, imageHeight - c.y);
            const glm::dvec3 step = glm::dvec3(beside.origin) + glm::dvec3(beside.direction) * rayT - (origin + direction * rayT);
            margin = std::min(edgeLength, kFoldMarginPixels * glm::length(step) / std::sqrt(lengthSquared));
        }
        if (!(farther > rayT + margin)) continue;
        const Candidate candidate{rayT, s, tolerance, i};  // i: the tile's own order, that of the objects and their edges
        if (n < 8) {
            candidates[n++] = candidate;
        } else {  // keep the eight nearest the eye
            int farthest = 0;
            for (int j = 1; j < 8; ++j)
                if (candidates[j].rayT > candidates[farthest].rayT) farthest = j;
            if (candidate.rayT < candidates[farthest].rayT) candidates[farthest] = candidate;
        }
    }
    // Nearest first (ties by edge), at most eight: an insertion sort.
    for (int j = 1; j < n; ++j)
        for (int at = j; at > 0; --at) {
            const Candidate &x = candidates[at], &y = candidates[at - 1];
            if (!(x.rayT != y.rayT ? x.rayT < y.rayT : x.edge < y.edge)) break;
            std::swap(candidates[at], candidates[at - 1]);
        }
    for (int j = 0; j < n; ++j) {
        const glm::dvec2 c = p + d * candidates[j].s;
        const LineHit hit = features_.traceHit(c.x, c.y);
        ++rays;
        if (hit.object == kNoHit || double(hit.t) >= candidates[j].rayT - candidates[j].tolerance) {
            t = candidates[j].s;
            owner = tileEdges_[candidates[j].edge].style;
            return true;
        }
    }
    return false;
}

}  // namespace celray
