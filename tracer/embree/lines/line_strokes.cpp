#include "tracer/embree/lines/line_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace celray {

namespace {

// The segments' end points welded by exact equality: node ids in order of first appearance.
struct Nodes {
    std::vector<std::uint32_t> ofA, ofB;  // per segment
    std::vector<glm::dvec2> point;
};

Nodes weldEnds(const std::vector<StrokeSegment>& segments) {
    const std::size_t n = segments.size();
    // Sort the 2n end points by position, then number the distinct ones by their first occurrence.
    std::vector<std::uint32_t> order(2 * n);
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(k);
    auto at = [&](std::uint32_t k) -> const glm::dvec2& { return k % 2 ? segments[k / 2].b : segments[k / 2].a; };
    auto less = [&](std::uint32_t l, std::uint32_t r) {
        const glm::dvec2 &p = at(l), &q = at(r);
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        return l < r;
    };
    std::sort(order.begin(), order.end(), less);
    std::vector<std::uint32_t> group(order.size()), firstOf;  // end point -> group, group -> first end point
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k == 0 || at(order[k]) != at(order[k - 1])) firstOf.push_back(order[k]);
        group[order[k]] = std::uint32_t(firstOf.size() - 1);
    }
    // Renumber the groups by their first end point, so ids follow the segments' order.
    std::vector<std::uint32_t> byFirst(firstOf.size());
    for (std::size_t g = 0; g < firstOf.size(); ++g) byFirst[g] = std::uint32_t(g);
    std::sort(byFirst.begin(), byFirst.end(), [&](std::uint32_t l, std::uint32_t r) { return firstOf[l] < firstOf[r]; });
    std::vector<std::uint32_t> id(firstOf.size());
    Nodes nodes;
    nodes.point.resize(firstOf.size());
    for (std::size_t rank = 0; rank < byFirst.size(); ++rank) {
        id[byFirst[rank]] = std::uint32_t(rank);
        nodes.point[rank] = at(firstOf[byFirst[rank]]);
    }
    nodes.ofA.resize(n);
    nodes.ofB.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
        nodes.ofA[s] = id[group[2 * s]];
        nodes.ofB[s] = id[group[2 * s + 1]];
    }
    return nodes;
}

}  // namespace

StrokeChains chainStrokes(const std::vector<StrokeSegment>& segments, double width, double height, double border) {
    const std::size_t n = segments.size();
    StrokeChains out;
    out.stroke.assign(n, 0);
    out.toEndA.assign(n, std::numeric_limits<double>::infinity());
    out.toEndB = out.toEndA;
    if (n == 0) return out;
    const Nodes nodes = weldEnds(segments);
    const std::size_t count = nodes.point.size();
    // The segments at each node (compressed rows). A point segment (a == b: the cell where a line
    // stops) is left out: it continues nothing, so the point it marks stays a free end.
    auto isPoint = [&](std::size_t s) { return nodes.ofA[s] == nodes.ofB[s]; };
    std::vector<std::uint32_t> first(count + 1, 0), at;
    for (std::size_t s = 0; s < n; ++s)
        if (!isPoint(s)) ++first[nodes.ofA[s] + 1], ++first[nodes.ofB[s] + 1];
    for (std::size_t k = 0; k < count; ++k) first[k + 1] += first[k];
    at.resize(first[count]);
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t s = 0; s < n; ++s)
        if (!isPoint(s)) at[fill[nodes.ofA[s]]++] = std::uint32_t(s), at[fill[nodes.ofB[s]]++] = std::uint32_t(s);
    auto length = [&](std::size_t s) { return glm::length(segments[s].b - segments[s].a); };
    auto other = [&](std::size_t s, std::uint32_t node) { return nodes.ofA[s] == node ? nodes.ofB[s] : nodes.ofA[s]; };

    // Strokes: connected sets, numbered by their first segment; a point segment joins the stroke
    // at its point (or is one of its own).
    constexpr std::uint32_t kUnset = 0xffffffffu;
    std::vector<std::uint32_t> strokeOf(n, kUnset), dotStroke(count, kUnset);
    std::vector<std::uint32_t> stack;
    for (std::size_t s0 = 0; s0 < n; ++s0) {
        if (strokeOf[s0] != kUnset) continue;
        if (isPoint(s0)) {
            const std::uint32_t node = nodes.ofA[s0];
            if (first[node + 1] > first[node]) continue;  // joined below, once its stroke has a number
            // A lone dot: the point segments at one point are one stroke.
            if (dotStroke[node] == kUnset) dotStroke[node] = std::uint32_t(out.strokeLength.size()), out.strokeLength.push_back(0.0);
            strokeOf[s0] = dotStroke[node];
            continue;
        }
        const auto id = std::uint32_t(out.strokeLength.size());
        out.strokeLength.push_back(0.0);
        strokeOf[s0] = id;
        stack.assign(1, std::uint32_t(s0));
        while (!stack.empty()) {
            const std::uint32_t s = stack.back();
            stack.pop_back();
            out.strokeLength[id] += length(s);
            for (const std::uint32_t node : {nodes.ofA[s], nodes.ofB[s]})
                for (std::uint32_t k = first[node]; k < first[node + 1]; ++k)
                    if (strokeOf[at[k]] == kUnset) strokeOf[at[k]] = id, stack.push_back(at[k]);
        }
    }
    for (std::size_t s = 0; s < n; ++s)
        if (strokeOf[s] == kUnset) strokeOf[s] = strokeOf[at[first[nodes.ofA[s]]]];
    out.stroke = std::move(strokeOf);

    // The length along the strokes to the nearest free end: shortest paths from every free end at
    // once (Dijkstra; ties broken by node id, so the order of equal lengths is fixed).
    auto onBorder = [&](const glm::dvec2& p) {
        return p.x < border || p.y < border || p.x > width - border || p.y > height - border;
    };
    std::vector<double> toEnd(count, std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (std::uint32_t node = 0; node < count; ++node) {
        // One segment, or none: a point segment alone (a crossing whose cells join it to nothing
        // else), a dot whose stroke has no length.
        const bool free = first[node + 1] - first[node] <= 1 && !onBorder(nodes.point[node]);
        if (free) toEnd[node] = 0.0, queue.push({0.0, node});
    }
    while (!queue.empty()) {
        const auto [d, node] = queue.top();
        queue.pop();
        if (d > toEnd[node]) continue;
        for (std::uint32_t k = first[node]; k < first[node + 1]; ++k) {
            const std::uint32_t s = at[k], next = other(s, node);
            const double through = d + length(s);
            if (through < toEnd[next]) toEnd[next] = through, queue.push({through, next});
        }
    }
    for (std::size_t s = 0; s < n; ++s) {
        out.toEndA[s] = toEnd[nodes.ofA[s]];
        out.toEndB[s] = toEnd[nodes.ofB[s]];
    }
    return out;
}

}  // namespace celray
