// celray::visibleStrokes (celray/strokes.hpp): the mesh's chains (mesh_strokes.hpp), each edge cut
// to its visible intervals (stroke_visibility.hpp), the intervals that meet at a chain's vertices
// joined again into one stroke.
#include <celray/strokes.hpp>

#include <atomic>
#include <chrono>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/error.hpp>
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/mesh_strokes.hpp"
#include "tracer/embree/lines/stroke_visibility.hpp"
#include "tracer/embree/worker_count.hpp"

namespace celray {

const char* strokeKindName(StrokeKind kind) {
    switch (kind) {
        case StrokeKind::Contour: return "contour";
        case StrokeKind::Crease: return "crease";
        case StrokeKind::Border: return "border";
        case StrokeKind::Material: return "material";
    }
    return "contour";
}

namespace {

using Intervals = std::vector<std::pair<double, double>>;

// One chain's strokes from its edges' visible intervals: a stroke runs on while one edge's interval
// ends at the vertex where the next edge's begins.
void assemble(const EdgeChain& chain, const std::vector<Intervals>& edges, const StrokeVisibility& visibility,
              std::vector<Stroke>& out) {
    const std::size_t first = out.size();
    const std::size_t segments = edges.size();
    bool running = false;  // the last stroke ends at the current vertex
    for (std::size_t s = 0; s < segments; ++s) {
        const glm::dvec3& a = chain.points[s];
        const glm::dvec3& b = chain.points[(s + 1) % chain.points.size()];
        for (const auto& [u0, u1] : edges[s]) {
            if (!(running && u0 == 0.0)) out.push_back(Stroke{chain.kind, chain.object, {visibility.project(a + (b - a) * u0)}, false});
            out.back().points.push_back(visibility.project(a + (b - a) * u1));
            running = u1 == 1.0;
        }
        if (edges[s].empty()) running = false;
    }
    if (!chain.closed || out.size() == first) return;
    // A loop: the stroke that reaches the start again continues into the first one.
    const bool startsAtZero = !edges.front().empty() && edges.front().front().first == 0.0;
    if (!running || !startsAtZero) return;
    if (out.size() - first == 1) {
        out.back().points.pop_back();  // the first point again
        out.back().closed = true;
        return;
    }
    Stroke& head = out[first];
    Stroke tail = std::move(out.back());
    out.pop_back();
    tail.points.pop_back();
    tail.points.insert(tail.points.end(), head.points.begin(), head.points.end());
    head.points = std::move(tail.points);
}

}  // namespace

std::vector<Stroke> visibleStrokes(const Scene& scene, const TraceScene& traced, const RenderOptions& options, StrokeStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const TraceScene::Impl& impl = TraceSceneAccess::impl(traced);
    const int width = scene.image.width, height = scene.image.height;
    std::vector<Stroke> strokes;
    std::size_t edgeCount = 0, rays = 0;
    std::size_t chainCount = 0;
    tbb::task_arena arena(arenaConcurrency(options.threads));
    arena.execute([&] {
        const std::vector<EdgeChain> chains = meshEdgeChains(scene, impl, CameraFacing::of(scene.camera, width, height), edgeCount);
        chainCount = chains.size();
        const StrokeVisibility visibility(impl.scene, impl.instances, scene.camera, width, height, double(traced.sceneScale()));
        // Every edge of every chain, in order: the rays run in parallel, each edge's result in its own slot.
        std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // (chain, segment)
        for (std::uint32_t c = 0; c < chains.size(); ++c) {
            const std::size_t segments = chains[c].points.size() - (chains[c].closed ? 0 : 1);
            for (std::uint32_t s = 0; s < segments; ++s) edges.push_back({c, s});
        }
        std::vector<Intervals> intervals(edges.size());
        std::vector<std::size_t> edgeRays(edges.size(), 0);
        std::atomic<bool> cancelled{false};
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.size(), 64), [&](const tbb::blocked_range<std::size_t>& range) {
            if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                cancelled = true;
                return;
            }
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const EdgeChain& chain = chains[edges[i].first];
                const std::uint32_t s = edges[i].second;
                intervals[i] = visibility.visibleIntervals(chain.points[s], chain.points[(s + 1) % chain.points.size()], chain.object,
                                                           edgeRays[i]);
            }
        });
        if (cancelled) throw Error("render interrupted");
        for (const std::size_t r : edgeRays) rays += r;
        std::size_t next = 0;
        for (const EdgeChain& chain : chains) {
            const std::size_t segments = chain.points.size() - (chain.closed ? 0 : 1);
            const std::vector<Intervals> ofChain(std::make_move_iterator(intervals.begin() + next),
                                                 std::make_move_iterator(intervals.begin() + next + segments));
            next += segments;
            assemble(chain, ofChain, visibility, strokes);
        }
    });
    if (stats) {
        stats->edges = edgeCount;
        stats->chains = chainCount;
        stats->rays = rays;
        stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return strokes;
}

}  // namespace celray
