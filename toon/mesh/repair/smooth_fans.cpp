#include "toon/mesh/repair/smooth_fans.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/repair/triangle_buckets.hpp"

// The OpenMesh builder (smooth_fans_openmesh.cpp) adds the faces one by one, which is serial and
// walks memory at random: 0.8 s at 1M triangles and 150 s at 10M, against 0.04 s for the plain
// vertex normals. This builder reads the same surface from the welded corners filed by vertex (a
// parallel counting sort) and walks each vertex's ring on its own, in parallel. It takes only the
// surfaces where it can tell what OpenMesh would build: each welded vertex is one fan of faces
// wound alike (a disc or, at a border, a half disc), so OpenMesh joins every face; anything else
// goes to OpenMesh. Each fan is summed in OpenMesh's order: from the face after a break, turning
// counter-clockwise; a ring without a break from the half-edge OpenMesh keeps at the vertex, the
// one of its last face (the face that closed the ring).

namespace celray {

namespace {

// normalAngle(a, b) > limit, with the atan2 taken only where the cosine cannot tell: for unit
// vectors the cosine is off by about 1e-16, so a margin of 1e-9 can never decide otherwise than
// the angle does. Symmetric in a and b to the bit, like normalAngle.
bool sharpBetween(const glm::vec3& a, const glm::vec3& b, double limit, double cosLimit) {
    const glm::dvec3 x(a), y(b);
    const double xx = glm::dot(x, x), yy = glm::dot(y, y);
    if (xx > 0.99 && xx < 1.01 && yy > 0.99 && yy < 1.01) {
        const double cosine = glm::dot(x, y) / std::sqrt(xx * yy);
        if (cosine > cosLimit + 1e-9) return false;
        if (cosine < cosLimit - 1e-9) return true;
    }
    return normalAngle(a, b) > limit;
}

// One vertex's corners and their ring: succ is the next corner counter-clockwise (the face across
// the corner's incoming edge), pred the one before (across its outgoing edge); -1 at a border.
struct Ring {
    std::vector<std::uint32_t> outs, ins;
    std::vector<std::pair<std::uint32_t, int>> byOut;
    std::vector<int> succ, pred;
    std::vector<unsigned char> breaks;
    std::vector<glm::dvec3> weights;
};

// Links the ring; false where the vertex is not one fan of faces wound alike. A ring is short
// (about six corners): searched in place; a long one (a pole's) through a sorted copy.
bool linkRing(Ring& ring, std::uint32_t v) {
    const int n = int(ring.outs.size());
    const std::uint32_t* outs = ring.outs.data();
    const std::uint32_t* ins = ring.ins.data();
    for (int j = 0; j < n; ++j)
        if (outs[j] == v || ins[j] == v || outs[j] == ins[j]) return false;
    constexpr int kShort = 16;
    if (n > kShort) {
        ring.byOut.clear();
        for (int j = 0; j < n; ++j) ring.byOut.emplace_back(outs[j], j);
        std::sort(ring.byOut.begin(), ring.byOut.end());
        for (int j = 1; j < n; ++j)
            if (ring.byOut[std::size_t(j)].first == ring.byOut[std::size_t(j - 1)].first) return false;  // an edge used twice one way
    } else {
        for (int j = 1; j < n; ++j)
            for (int i = 0; i < j; ++i)
                if (outs[i] == outs[j]) return false;
    }
    auto cornerWithOut = [&](std::uint32_t out) {
        if (n > kShort) {
            const auto it = std::lower_bound(ring.byOut.begin(), ring.byOut.end(), std::make_pair(out, std::numeric_limits<int>::min()));
            return it != ring.byOut.end() && it->first == out ? it->second : -1;
        }
        for (int j = 0; j < n; ++j)
            if (outs[j] == out) return j;
        return -1;
    };
    ring.succ.assign(std::size_t(n), -1);
    ring.pred.assign(std::size_t(n), -1);
    for (int j = 0; j < n; ++j) {
        const int next = cornerWithOut(ins[j]);
        if (next < 0) continue;
        if (ring.pred[std::size_t(next)] >= 0) return false;
        ring.succ[std::size_t(j)] = next;
        ring.pred[std::size_t(next)] = j;
    }
    int first = 0, borders = 0;
    for (int j = 0; j < n; ++j)
        if (ring.pred[std::size_t(j)] < 0) first = j, ++borders;
    if (borders > 1) return false;  // several fans meet at the vertex
    int steps = 0;
    for (int j = first; j >= 0 && steps <= n;) {
        ++steps;
        j = ring.succ[std::size_t(j)];
        if (j == first) break;
    }
    return steps == n;
}

}  // namespace

bool smoothFansInParallel(const SmoothFanInput& in, SmoothFans& out) {
    const std::vector<glm::uvec3>& triangles = in.triangles;
    const std::size_t triangleCount = triangles.size();
    if (3 * triangleCount >= std::numeric_limits<std::uint32_t>::max()) return false;
    // Positions that were distinct already (a mesh welded before) are their own welded vertices.
    const bool alreadyWelded = in.weldedCount == in.positions.size();
    std::vector<glm::uvec3> weldedCopy;
    if (!alreadyWelded) {
        resizeOnHugePages(weldedCopy, triangleCount);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangleCount, 1 << 14), [&](const auto& range) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = triangles[i];
                weldedCopy[i] = glm::uvec3(in.welded[t.x], in.welded[t.y], in.welded[t.z]);
            }
        });
    }
    const std::vector<glm::uvec3>& welded = alreadyWelded ? triangles : weldedCopy;
    // Each welded vertex's corners, in triangle order: its last is in the face that closed its ring.
    TriangleBuckets<std::uint32_t, std::uint32_t> corners = fileTriangleEntries<std::uint32_t, std::uint32_t>(
        in.weldedCount, welded, [](const glm::uvec3& t, int corner) { return std::size_t(t[corner]); },
        [](const glm::uvec3&, std::size_t i, int corner) { return std::uint32_t(3 * i + std::size_t(corner)); });

    // Every corner is in one fan and written below: no zero fill (36 MB at 1M triangles).
    out.cornerNormals.reset(new glm::vec3[3 * triangleCount]);
    adviseHugePages(out.cornerNormals.get(), 3 * triangleCount * sizeof(glm::vec3));
    out.isolatedFaces = 0;
    const double cosLimit = std::cos(in.limit);
    std::atomic<bool> manifold{true};
    std::atomic<std::size_t> sharpEdges{0};
    tbb::enumerable_thread_specific<Ring> rings;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, in.weldedCount, 1 << 12), [&](const auto& range) {
        if (!manifold.load(std::memory_order_relaxed)) return;
        Ring& ring = rings.local();
        std::size_t sharp = 0;
        for (std::size_t vertex = range.begin(); vertex != range.end(); ++vertex) {
            const std::uint32_t v = std::uint32_t(vertex);
            const std::uint32_t* first = corners.begin(vertex);
            const int n = int(corners.end(vertex) - first);
            if (n == 0) continue;  // a position no triangle uses
            ring.outs.resize(std::size_t(n));
            ring.ins.resize(std::size_t(n));
            for (int j = 0; j < n; ++j) {
                const std::uint32_t c = first[j];
                const glm::uvec3& t = welded[c / 3];
                ring.outs[std::size_t(j)] = t[int((c + 1) % 3)];
                ring.ins[std::size_t(j)] = t[int((c + 2) % 3)];
            }
            if (!linkRing(ring, v)) {
                manifold.store(false, std::memory_order_relaxed);
                return;
            }
            // A fan ends at a border and at a sharp edge; each edge is counted at its lower vertex.
            ring.breaks.assign(std::size_t(n), 0);
            bool anyBreak = false;
            for (int j = 0; j < n; ++j) {
                const int across = ring.pred[std::size_t(j)];
                bool ends = across < 0;
                if (!ends) {
                    ends = sharpBetween(in.faceNormals[first[j] / 3], in.faceNormals[first[across] / 3], in.limit, cosLimit);
                    if (ends && v < ring.outs[std::size_t(j)]) ++sharp;
                }
                ring.breaks[std::size_t(j)] = ends;
                anyBreak |= ends;
            }
            ring.weights.resize(std::size_t(n));
            for (int j = 0; j < n; ++j) {
                const std::uint32_t c = first[j];
                ring.weights[std::size_t(j)] = glm::dvec3(in.faceNormals[c / 3]) * cornerAngle(in.positions, triangles[c / 3], int(c % 3));
            }
            // Each fan from its first corner, counter-clockwise: summed, then its corners take the sum.
            auto fanFrom = [&](int start) {
                glm::dvec3 sum(0.0);
                int j = start;
                do {
                    sum += ring.weights[std::size_t(j)];
                    j = ring.succ[std::size_t(j)];
                } while (j >= 0 && j != start && !ring.breaks[std::size_t(j)]);
                const double length = glm::length(sum);
                j = start;
                do {
                    const std::uint32_t c = first[j];
                    // Faces folded flat onto each other cancel; the corner then keeps its face's normal.
                    out.cornerNormals[c] = length > 0.0 ? glm::vec3(sum / length) : in.faceNormals[c / 3];
                    j = ring.succ[std::size_t(j)];
                } while (j >= 0 && j != start && !ring.breaks[std::size_t(j)]);
            };
            if (!anyBreak)
                fanFrom(n - 1);
            else
                for (int j = 0; j < n; ++j)
                    if (ring.breaks[std::size_t(j)]) fanFrom(j);
        }
        sharpEdges.fetch_add(sharp, std::memory_order_relaxed);
    });
    out.sharpEdges = sharpEdges.load();
    if (alreadyWelded) out.cornersOfVertex = std::move(corners);  // the split files the same corners
    return manifold.load();
}

}  // namespace celray
