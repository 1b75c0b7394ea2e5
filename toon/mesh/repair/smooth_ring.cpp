#include "toon/mesh/repair/smooth_ring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "toon/mesh/repair/smooth_fans.hpp"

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

// Links the ring; false where the vertex is not one fan of faces wound alike. A ring is short
// (about six corners): searched in place; a long one (a pole's) through a sorted copy.
bool linkRing(SmoothRing& ring, std::uint32_t v) {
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

void gatherSmoothRing(SmoothRing& ring, const SmoothRingCorners& at, const std::vector<glm::uvec3>& welded) {
    const std::size_t n = std::size_t(at.n);
    ring.outs.resize(n);
    ring.ins.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        const std::uint32_t c = at.corners[j];
        const glm::uvec3& t = welded[c / 3];
        ring.outs[j] = t[int((c + 1) % 3)];
        ring.ins[j] = t[int((c + 2) % 3)];
    }
}

bool smoothRingNormals(SmoothRing& ring, const SmoothRingCorners& at, std::size_t& sharp) {
    const int n = at.n;
    if (!linkRing(ring, at.vertex)) return false;
    // A fan ends at a border and at a sharp edge; each edge is counted at its lower vertex.
    ring.breaks.assign(std::size_t(n), 0);
    bool anyBreak = false;
    for (int j = 0; j < n; ++j) {
        const int across = ring.pred[std::size_t(j)];
        bool ends = across < 0;
        if (!ends) {
            ends = sharpBetween(ring.faces[std::size_t(j)], ring.faces[std::size_t(across)], at.limit, at.cosLimit);
            if (ends && at.vertex < ring.outs[std::size_t(j)]) ++sharp;
        }
        ring.breaks[std::size_t(j)] = ends;
        anyBreak |= ends;
    }
    ring.weights.resize(std::size_t(n));
    for (int j = 0; j < n; ++j) {
        const std::uint32_t c = at.corners[j];
        ring.weights[std::size_t(j)] = glm::dvec3(ring.faces[std::size_t(j)]) * cornerAngle(at.positions, at.triangles[c / 3], int(c % 3));
    }
    ring.normals.resize(std::size_t(n));
    // Each fan from its first corner, counter-clockwise: summed, then its corners take the sum.
    auto fanFrom = [&](int start) {
        glm::dvec3 sum(0.0);
        int j = start;
        do {
            sum += ring.weights[std::size_t(j)];
            j = ring.succ[std::size_t(j)];
        } while (j >= 0 && j != start && !ring.breaks[std::size_t(j)]);
        const double length = glm::length(sum);
        const bool cancelled = !(length > 0.0);
        const glm::vec3 normal = cancelled ? glm::vec3(0.0f) : glm::vec3(sum / length);  // once per fan, not per corner
        j = start;
        do {
            // Faces folded flat onto each other cancel; the corner then keeps its face's normal.
            ring.normals[std::size_t(j)] = cancelled ? ring.faces[std::size_t(j)] : normal;
            j = ring.succ[std::size_t(j)];
        } while (j >= 0 && j != start && !ring.breaks[std::size_t(j)]);
    };
    if (!anyBreak)
        fanFrom(n - 1);
    else
        for (int j = 0; j < n; ++j)
            if (ring.breaks[std::size_t(j)]) fanFrom(j);
    return true;
}

}  // namespace celray
