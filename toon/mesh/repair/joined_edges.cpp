#include "toon/mesh/repair/joined_edges.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace celray {

namespace {

constexpr std::size_t kChunk = std::size_t(1) << 14;  // triangles: fixed chunks keep the edge order for any thread count
// A face thinner than this (the sine of its angle at the edge) has a normal its rounded image may
// contradict: a cluster holding one is always tested edge by edge.
constexpr double kThinFace = 1e-5;
// The share of the camera's distance a face's side must clear to be trusted without the exact
// test: far above the rounding of that test (double, about 1e-15 relative).
constexpr double kSideMargin = 1e-4;

// The corner of triangle u at neither end of the edge (its positions pa, pb); -1 if none.
int oppositeCorner(const TriangleMesh& mesh, const glm::uvec3& u, const glm::vec3& pa, const glm::vec3& pb) {
    for (int c = 0; c < 3; ++c) {
        const glm::vec3& p = mesh.positions[u[c]];
        if (p != pa && p != pb) return c;
    }
    return -1;
}

std::vector<JoinedEdge> findEdges(const TriangleMesh& mesh, const TriangleAdjacency& adjacency) {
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
                    if (mesh.positions[ia] != mesh.positions[ib]) found[chunk].push_back({ia, ib, io, kBorderEdge, std::uint32_t(t), kNoTriangle});
                    continue;
                }
                if (u < t) continue;  // each joined edge once, from its lower triangle
                const int opposite = oppositeCorner(mesh, mesh.triangles[u], mesh.positions[ia], mesh.positions[ib]);
                if (opposite < 0) continue;
                // u continues t's winding when it runs the edge the other way, b to a.
                const glm::uvec3& across = mesh.triangles[u];
                const bool flipped = mesh.positions[across[(opposite + 1) % 3]] != mesh.positions[ib];
                found[chunk].push_back({ia, ib, io, across[opposite], std::uint32_t(t), u | (flipped ? kAcrossFlipped : 0u)});
            }
        }
    });
    std::size_t total = 0;
    for (const std::vector<JoinedEdge>& part : found) total += part.size();
    std::vector<JoinedEdge> edges;
    edges.reserve(total);
    for (const std::vector<JoinedEdge>& part : found) edges.insert(edges.end(), part.begin(), part.end());
    return edges;
}

// The unit normal of the face through a and b whose third corner is c, or zero when the face is
// too thin to trust.
glm::dvec3 faceNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, n = glm::cross(ab, ac);
    const double length = glm::length(n);
    if (!(length > kThinFace * glm::length(ab) * glm::length(ac))) return glm::dvec3(0.0);
    return n / length;
}

// Three 10-bit coordinates interleaved.
std::uint32_t spreadBits(std::uint32_t v) {
    v = (v | (v << 16)) & 0x030000ffu;
    v = (v | (v << 8)) & 0x0300f00fu;
    v = (v | (v << 4)) & 0x030c30c3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
}

std::vector<std::uint32_t> mortonOrder(const TriangleMesh& mesh, const std::vector<JoinedEdge>& edges) {
    glm::vec3 low(HUGE_VALF), high(-HUGE_VALF);
    for (const glm::vec3& p : mesh.positions) low = glm::min(low, p), high = glm::max(high, p);
    const glm::vec3 extent = glm::max(high - low, glm::vec3(1e-30f));
    std::vector<std::uint64_t> keys(edges.size());
    tbb::parallel_for(std::size_t(0), edges.size(), [&](std::size_t i) {
        const glm::vec3 mid = 0.5f * (mesh.positions[edges[i].a] + mesh.positions[edges[i].b]);
        const glm::vec3 cell = glm::clamp((mid - low) / extent * 1023.0f, glm::vec3(0.0f), glm::vec3(1023.0f));
        const std::uint32_t code = spreadBits(std::uint32_t(cell.x)) | (spreadBits(std::uint32_t(cell.y)) << 1) | (spreadBits(std::uint32_t(cell.z)) << 2);
        keys[i] = (std::uint64_t(code) << 32) | std::uint64_t(i);  // unique keys: the same order for any thread count
    });
    tbb::parallel_sort(keys.begin(), keys.end());
    std::vector<std::uint32_t> order(edges.size());
    for (std::size_t i = 0; i < keys.size(); ++i) order[i] = std::uint32_t(keys[i] & 0xffffffffu);
    return order;
}

JoinedEdgeCluster boundCluster(const TriangleMesh& mesh, const JoinedEdges& joined, std::uint32_t begin, std::uint32_t end) {
    const std::vector<JoinedEdge>& edges = joined.edges;
    JoinedEdgeCluster cluster;
    cluster.begin = begin, cluster.end = end;
    glm::dvec3 low(HUGE_VAL), high(-HUGE_VAL), sum(0.0);
    // Both faces oriented as the lower triangle's winding runs on across the edge: on a mesh wound
    // one way these are the faces' own normals, so a smooth patch's cone is narrow.
    std::vector<glm::dvec3> normals;
    normals.reserve(2 * std::size_t(end - begin));
    for (std::uint32_t i = begin; i != end; ++i) {
        const JoinedEdge& e = edges[joined.order[i]];
        if (e.p == kBorderEdge) return cluster;  // drawn facing or not
        const glm::dvec3 a(mesh.positions[e.a]), b(mesh.positions[e.b]);
        const glm::dvec3 n1 = faceNormal(a, b, glm::dvec3(mesh.positions[e.o]));
        const glm::dvec3 n2 = -faceNormal(a, b, glm::dvec3(mesh.positions[e.p]));
        if (n1 == glm::dvec3(0.0) || n2 == glm::dvec3(0.0)) return cluster;
        normals.push_back(n1), normals.push_back(n2);
        sum += n1 + n2;
        low = glm::min(low, a), high = glm::max(high, a);
    }
    const double sumLength = glm::length(sum);
    if (!(sumLength > 0.0) || !std::isfinite(sumLength)) return cluster;
    cluster.axis = sum / sumLength;
    double cosHalf = 1.0;
    for (const glm::dvec3& n : normals) cosHalf = std::min(cosHalf, glm::dot(cluster.axis, n));
    if (!(cosHalf > 0.0)) return cluster;  // a half-space or more: no camera sees one side only
    cluster.center = 0.5 * (low + high);
    for (std::uint32_t i = begin; i != end; ++i)
        cluster.radius = std::max(cluster.radius, glm::length(glm::dvec3(mesh.positions[edges[joined.order[i]].a]) - cluster.center));
    cluster.cosHalf = cosHalf;
    cluster.sinHalf = std::sqrt(std::max(0.0, 1.0 - cosHalf * cosHalf));
    cluster.bounded = std::isfinite(cluster.radius);
    return cluster;
}

std::vector<glm::vec3> faceNormals(const TriangleMesh& mesh) {
    std::vector<glm::vec3> normals(mesh.triangleCount());
    tbb::parallel_for(std::size_t(0), mesh.triangleCount(), [&](std::size_t t) {
        const glm::uvec3& tri = mesh.triangles[t];
        const glm::dvec3 p0(mesh.positions[tri[0]]), p1(mesh.positions[tri[1]]), p2(mesh.positions[tri[2]]);
        const double l0 = glm::length(p1 - p0), l1 = glm::length(p2 - p1), l2 = glm::length(p0 - p2);
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        const double length = glm::length(n);
        // Thin at any corner: the exact test may take its side from any of them.
        const bool thin = !(length > kThinFace * std::max({l0 * l1, l1 * l2, l2 * l0}));
        normals[t] = thin || !std::isfinite(length) ? glm::vec3(0.0f) : glm::vec3(n / length);
    });
    return normals;
}

}  // namespace

JoinedEdges joinedEdges(const TriangleMesh& mesh, const TriangleAdjacency& adjacency) {
    JoinedEdges joined;
    joined.edges = findEdges(mesh, adjacency);
    joined.order = mortonOrder(mesh, joined.edges);
    joined.faceNormals = faceNormals(mesh);
    const std::size_t clusters = (joined.edges.size() + kJoinedEdgeCluster - 1) / kJoinedEdgeCluster;
    joined.clusters.resize(clusters);
    tbb::parallel_for(std::size_t(0), clusters, [&](std::size_t k) {
        const std::uint32_t begin = std::uint32_t(k * kJoinedEdgeCluster);
        const std::uint32_t end = std::uint32_t(std::min(joined.edges.size(), (k + 1) * kJoinedEdgeCluster));
        joined.clusters[k] = boundCluster(mesh, joined, begin, end);
    });
    return joined;
}

bool clusterMayHoldContour(const JoinedEdgeCluster& cluster, const glm::dvec4& centre) {
    if (!cluster.bounded) return true;
    // A face through edge end x with unit normal n sees the camera on the side of
    // n . (centre.xyz - centre.w x), the sign the exact test's image orientation takes. With x
    // within `radius` of `center` and n within the cone, that lies within |w| radius of
    // n . g, g = centre.xyz - centre.w center, which the cone bounds by |g| cos(angle(n, g)).
    const glm::dvec3 g = glm::dvec3(centre) - centre.w * cluster.center;
    const double length = glm::length(g);
    if (!(length > 0.0) || !std::isfinite(length)) return true;
    const double slack = std::abs(centre.w) * cluster.radius;
    const double margin = kSideMargin * (length + slack);
    const double cosPhi = std::clamp(glm::dot(cluster.axis, g) / length, -1.0, 1.0);
    const double sinPhi = std::sqrt(std::max(0.0, 1.0 - cosPhi * cosPhi));
    const double nearest = length * (cosPhi * cluster.cosHalf - sinPhi * cluster.sinHalf);  // cos(phi + half)
    if (nearest > slack + margin) return false;  // every face towards the camera
    const bool apart = cosPhi < cluster.cosHalf;  // phi beyond the half-angle: the cone does not hold g
    const double farthest = length * (cosPhi * cluster.cosHalf + sinPhi * cluster.sinHalf);  // cos(phi - half)
    if (apart && farthest < -(slack + margin)) return false;  // every face away from it
    return true;
}

}  // namespace celray
