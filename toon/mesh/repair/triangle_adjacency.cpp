#include "toon/mesh/repair/triangle_adjacency.hpp"

#include <algorithm>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/repair/edge_buckets.hpp"
#include "toon/mesh/repair/vertex_weld.hpp"

namespace celray {

namespace {

// What is filed for one use of an edge under its lower welded vertex: the higher one, and which
// triangle's which edge uses it. Sorted by (high, use) the uses of one edge are a run, in triangle
// order, whatever order the buckets were filled in.
struct EdgeUse {
    std::uint32_t high;
    std::uint32_t use;  // 3 * triangle + edge
    bool operator<(const EdgeUse& o) const { return high != o.high ? high < o.high : use < o.use; }
};

// The shading normals of two corners that sit at one position agree: one vertex, or equal normals.
bool sameNormal(const TriangleMesh& mesh, std::uint32_t a, std::uint32_t b) {
    if (a == b) return true;
    if (mesh.normals.size() != mesh.positions.size()) return false;  // no normals: only a shared vertex is smooth
    return mesh.normals[a] == mesh.normals[b];
}

// The vertex of triangle t at welded vertex w (t has it at exactly one corner here).
std::uint32_t cornerAt(const TriangleMesh& mesh, const std::vector<std::uint32_t>& weld, std::uint32_t t, std::uint32_t w) {
    const glm::uvec3& tri = mesh.triangles[t];
    for (int c = 0; c < 3; ++c)
        if (weld[tri[c]] == w) return tri[c];
    return tri[0];
}

}  // namespace

TriangleAdjacency triangleAdjacency(const TriangleMesh& mesh) {
    TriangleAdjacency out;
    const std::size_t count = mesh.triangleCount();
    out.across.assign(count, {kNoTriangle, kNoTriangle, kNoTriangle});
    out.smoothAcross.assign(count, 0);
    if (count == 0 || 3 * count >= std::numeric_limits<std::uint32_t>::max()) return out;

    const WeldedVertices weld = weldByPosition(mesh.positions);
    const std::vector<std::uint32_t>& index = weld.index;
    std::vector<glm::uvec3> welded;
    resizeOnHugePages(welded, count);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1 << 14), [&](const auto& range) {
        for (std::size_t t = range.begin(); t != range.end(); ++t) {
            const glm::uvec3 v = mesh.triangles[t];
            welded[t] = glm::uvec3(index[v.x], index[v.y], index[v.z]);
        }
    });
    const EdgeBuckets<std::uint32_t, EdgeUse> edges = fileEdgesByLowerVertex<std::uint32_t, EdgeUse>(
        weld.positions.size(), welded,
        [](std::uint32_t, std::uint32_t high, std::size_t t, int k) { return EdgeUse{high, std::uint32_t(3 * t + std::size_t(k))}; });

    // Each edge's uses lie in one bucket, so the buckets are joined independently: each pair of
    // uses is written by the one task that holds its bucket. A triangle's three edges lie in three
    // buckets, so their smooth bits are kept one byte per edge and packed after.
    std::vector<std::uint8_t> smoothEdge;
    resizeOnHugePages(smoothEdge, 3 * count);
    std::fill(smoothEdge.begin(), smoothEdge.end(), std::uint8_t(0));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, weld.positions.size(), 1 << 12), [&](const auto& range) {
        for (std::size_t low = range.begin(); low != range.end(); ++low) {
            EdgeUse* first = edges.begin(low);
            EdgeUse* last = edges.end(low);
            std::sort(first, last);
            for (EdgeUse* run = first; run != last;) {
                EdgeUse* end = run + 1;
                while (end != last && end->high == run->high) ++end;
                // A degenerate edge (both ends at one position) files itself with high == low.
                if (end - run == 2 && run->high != std::uint32_t(low)) {
                    const std::uint32_t t = run[0].use / 3, u = run[1].use / 3;
                    const int kt = int(run[0].use % 3), ku = int(run[1].use % 3);
                    if (t != u) {
                        out.across[t][std::size_t(kt)] = u;
                        out.across[u][std::size_t(ku)] = t;
                        const std::uint32_t lowW = std::uint32_t(low), highW = run->high;
                        if (sameNormal(mesh, cornerAt(mesh, index, t, lowW), cornerAt(mesh, index, u, lowW)) &&
                            sameNormal(mesh, cornerAt(mesh, index, t, highW), cornerAt(mesh, index, u, highW))) {
                            smoothEdge[run[0].use] = 1;
                            smoothEdge[run[1].use] = 1;
                        }
                    }
                }
                run = end;
            }
        }
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1 << 14), [&](const auto& range) {
        for (std::size_t t = range.begin(); t != range.end(); ++t)
            out.smoothAcross[t] = std::uint8_t(smoothEdge[3 * t] | smoothEdge[3 * t + 1] << 1 | smoothEdge[3 * t + 2] << 2);
    });
    return out;
}

}  // namespace celray
