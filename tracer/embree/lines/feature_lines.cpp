#include "tracer/embree/lines/feature_lines.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include <memory>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <celray/error.hpp>
#include "toon/base/timing.hpp"
#include "toon/base/fresh_memory.hpp"
#include "tracer/embree/lines/contour_edges.hpp"
#include "tracer/embree/lines/line_coverage.hpp"
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/lines/line_grid.hpp"
#include "tracer/embree/lines/line_row_surfaces.hpp"
#include "tracer/embree/lines/reflected_lines.hpp"
#include "tracer/embree/lines/short_strokes.hpp"

namespace celray {

namespace {

// 2^-6 of the grid spacing: the crossing's error is then under 1/128 pixel at quality 1, far
// below what the 0.25 px width target can see, for six rays per crossing.
constexpr int kBisectionSteps = 6;

void checkCancel(const RenderOptions& options) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw LinesCancelled();
}

// `traced`: the pixels a windowed render traces (RenderOptions::window); the grid points beyond
// them read as background, as the tiles' pixel-centre hits do.
void traceGrid(LineGrid& grid, const LineFeatures& features, std::atomic<std::size_t>& rays, const RenderOptions& options,
               const PixelWindow& traced) {
    const std::size_t points = std::size_t(grid.width) * std::size_t(grid.height);
    grid.traced.resize(points);
    tbb::parallel_for(tbb::blocked_range<int>(0, grid.height, 4), [&](const tbb::blocked_range<int>& rows) {
        checkCancel(options);
        std::size_t count = 0;
        for (int j = rows.begin(); j != rows.end(); ++j) {
            const bool rowIn = grid.y(j) >= traced.y0 && grid.y(j) < traced.y1;
            for (int i = 0; i < grid.width; ++i) {
                if (!rowIn || grid.x(i) < traced.x0 || grid.x(i) >= traced.x1) {
                    grid.traced[grid.index(i, j)] = kNoLineHit;
                    continue;
                }
                grid.traced[grid.index(i, j)] = features.traceHit(grid.x(i), grid.y(j));
                ++count;
            }
        }
        rays += count;
    });
    grid.hits = grid.traced.data();
}

// The grid points of one row, their surfaces computed only when an edge needs them.
class SampleRow {
public:
    SampleRow(const LineGrid& grid, const LineFeatures& features, const LinePaths* paths)
        : grid_(grid), features_(features), paths_(paths), samples_(std::size_t(grid.width)), ready_(std::size_t(grid.width)) {}
    void reset(int j) {
        j_ = j;
        std::fill(ready_.begin(), ready_.end(), 0);
        useRow_ = features_.camera().unprojects();
        if (useRow_) row_ = features_.camera().row(features_.imageHeight() - grid_.y(j));
    }
    std::uint32_t object(int i) const { return grid_.objectAt(grid_.index(i, j_)); }
    std::uint32_t primitive(int i) const { return grid_.primitiveAt(grid_.index(i, j_)); }
    const LineHit& hit(int i) const { return grid_.hits[grid_.index(i, j_)]; }
    const LineSample& sample(int i) {
        if (!ready_[std::size_t(i)]) {
            const std::size_t k = grid_.index(i, j_);
            samples_[std::size_t(i)] = paths_ ? paths_->sample(grid_.hits[k], grid_.paths[k])
                                              : features_.fromHit(grid_.hits[k], grid_.x(i), grid_.y(j_), useRow_ ? &row_ : nullptr);
            ready_[std::size_t(i)] = 1;
        }
        return samples_[std::size_t(i)];
    }
    glm::dvec2 point(int i) const { return {grid_.x(i), grid_.y(j_)}; }
    const LinePath& path(int i) const { return grid_.paths[grid_.index(i, j_)]; }  // the second grid's

private:
    const LineGrid& grid_;
    const LineFeatures& features_;
    const LinePaths* paths_;  // the second grid's: points seen along their paths
    std::vector<LineSample> samples_;
    std::vector<std::uint8_t> ready_;
    RayCamera::Row row_{};
    bool useRow_ = false;
    int j_ = 0;
};

// The line between grid points a and b, and its crossing by bisection: the midpoint joins a's
// side when it shows no line against a. Where `contours` is given (a contour edge of either
// point's object is filed near), a visible contour edge between them takes the crossing first,
// from every kind but a drawn outline (contour_edges.hpp). `exact`: the quick test left the pair
// to the exact one. `paths`: the points are the second grid's (reflected_lines.hpp), of one path;
// the bisection's rays follow their paths, and a midpoint on another path joins b's side. Returns
// the rays traced.
std::size_t findCrossing(const LineFeatures& features, SampleRow& rowA, int ia, SampleRow& rowB, int ib, CrossingRow& out,
                         int edge, bool exact, const ContourEdges* contours, const LinePaths* paths) {
    const std::uint32_t objectA = rowA.object(ia), objectB = rowB.object(ib);
    std::size_t rays = 0;
    // The width by depth reads how far the owner's surface lies, at its grid point.
    auto ownerDistance = [&](std::uint32_t owner, int side) {
        if (!features.style(owner).reducesWithDepth()) return 0.0f;
        const LineSample& sample = side == 0 ? rowA.sample(ia) : rowB.sample(ib);
        // Seen along a path, the surface lies as far as the path is long (its virtual image).
        return float(paths ? std::sqrt(sample.distanceSquared) : features.eyeDistance(sample));
    };
    auto contour = [&](LineEvent& event) {
        if (!contours || (event.kind == kLineOutline)) return false;
        double t = 0.0;
        std::uint32_t owner = kNoHit;
        if (!contours->crossing(rowA.point(ia), rowB.point(ib), rowA.hit(ia), rowB.hit(ib), t, owner, rays)) return false;
        out.push_back({edge, {float(t), kLineContour, owner, ownerDistance(owner, features.styleObject(owner) == objectA ? 0 : 1)}});
        return true;
    };
    LineEvent none;
    if (!exact) return contour(none) ? rays : 0;
    LineSample idsA, idsB;  // an outline whose owner the ids alone decide needs no surfaces
    const LineSample* a = &idsA;
    const LineSample* b = &idsB;
    bool surfaces = features.needsSurfaces(objectA, objectB);
    if (surfaces) {
        a = &rowA.sample(ia);  // references into the rows, which do not move while this runs
        b = &rowB.sample(ib);
    } else {
        idsA.object = objectA, idsB.object = objectB;
        idsA.primitive = rowA.primitive(ia), idsB.primitive = rowB.primitive(ib);
        // The slot picks the style (its priority): one lookup per pair, only where slots have styles.
        if (objectA != kNoHit) idsA.material = features.material(objectA, idsA.primitive);
        if (objectB != kNoHit) idsB.material = features.material(objectB, idsB.primitive);
    }
    // Two triangles of one object whose style draws no crease, depth or material line: only
    // an outline could lie between them, and there is none on one object.
    if (!surfaces && objectA == objectB) return contour(none) ? rays : 0;
    LineEvent event = features.classify(*a, *b);
    if (contour(event)) return rays;
    if (!event) return 0;
    if (paths && !features.style(event.owner).inReflections) return 0;
    const glm::dvec2 pa = rowA.point(ia), pb = rowB.point(ib);
    double low = 0.0, high = 1.0;
    for (int step = 0; step < kBisectionSteps; ++step) {
        const double mid = 0.5 * (low + high);
        const glm::dvec2 p = pa + (pb - pa) * mid;
        std::uint64_t key = 0;
        const LineSample m = paths ? paths->trace(p.x, p.y, key, &rays) : features.trace(p.x, p.y);
        if (!surfaces && features.needsSurfaces(objectA, m.object)) {
            a = &rowA.sample(ia);  // the midpoint met a's object again: compare the surfaces
            surfaces = true;
        }
        if ((paths && key != rowA.path(ia).key) || features.classify(*a, m))
            high = mid;
        else
            low = mid;
    }
    out.push_back({edge, {float(0.5 * (low + high)), event.kind, event.owner, ownerDistance(event.owner, event.side)}});
    if (paths) out.back().crossing.weight = (event.side == 0 ? rowA.path(ia) : rowB.path(ib)).weight;
    return paths ? rays : rays + kBisectionSteps;  // a path's rays are counted as they are traced
}

void findCrossings(LineGrid& grid, const LineFeatures& features, const ContourEdges* contours, std::atomic<std::size_t>& rays,
                   const RenderOptions& options, const LinePaths* paths = nullptr) {
    grid.across.assign(std::size_t(grid.height), {});
    grid.down.assign(std::size_t(grid.height), {});
    // The quick test computes the rays as the exact one does from the camera's rows, so it runs
    // where the exact test uses them, and where some object draws a line on its own surface.
    bool quick = features.camera().unprojects() && !paths;  // the second grid's rays are not the camera's
    if (quick) {
        bool anySurfaceKinds = false;
        for (std::uint32_t object = 0; object < features.objectCount(); ++object) anySurfaceKinds |= features.needsSurfaces(object, object);
        quick = anySurfaceKinds && grid.height > 0;
    }
    std::unique_ptr<GridColumns> columns;
    auto rayRow = [&](int j) { return features.camera().row(features.imageHeight() - grid.y(j)); };
    if (quick) {
        std::vector<double> windowX(std::size_t(grid.width));
        for (int i = 0; i < grid.width; ++i) windowX[std::size_t(i)] = grid.x(i);
        columns = std::make_unique<GridColumns>(rayRow(0), windowX);
    }
    struct RowBuffers {
        std::unique_ptr<SampleRow> samples[2];
        std::unique_ptr<RowSurfaces> surfaces[2];
    };
    tbb::enumerable_thread_specific<RowBuffers> buffers;
    // Chunks of 16 rows: the first row of each is sampled twice (once as the last of the chunk above).
    tbb::parallel_for(tbb::blocked_range<int>(0, grid.height, 16), [&](const tbb::blocked_range<int>& rows) {
        checkCancel(options);
        // Each worker keeps its two rows of samples for every chunk it runs: fresh ones per chunk
        // would be megabytes of newly mapped pages per frame (a row of 1920 samples is 140 KiB).
        RowBuffers& local = buffers.local();
        if (!local.samples[0]) {
            for (int k = 0; k < 2; ++k) {
                local.samples[k] = std::make_unique<SampleRow>(grid, features, paths);
                if (quick) local.surfaces[k] = std::make_unique<RowSurfaces>(grid.width);
            }
        }
        SampleRow* current = local.samples[0].get();
        SampleRow* next = local.samples[1].get();
        RowSurfaces* currentSurfaces = local.surfaces[0].get();
        RowSurfaces* nextSurfaces = local.surfaces[1].get();
        std::size_t traced = 0;
        current->reset(rows.begin());
        if (quick) currentSurfaces->compute(grid.hits + grid.index(0, rows.begin()), rayRow(rows.begin()), *columns, features);
        for (int j = rows.begin(); j != rows.end(); ++j) {
            const bool below = j + 1 < grid.height;
            if (below) {
                next->reset(j + 1);
                if (quick) nextSurfaces->compute(grid.hits + grid.index(0, j + 1), rayRow(j + 1), *columns, features);
            }
            // Most edges join two points on one triangle (or both on the background): a tight scan
            // of the ids skips them before any surface is looked at.
            const LineHit* row = grid.hits + grid.index(0, j);
            const LineHit* rowBelow = below ? row + grid.width : nullptr;
            auto differ = [](const LineHit& a, const LineHit& b) { return a.object != b.object || a.primitive != b.primitive; };
            // The second grid compares two points only on one path (its keys are 0 off mirrors).
            const LinePath* path = paths ? grid.paths.data() + grid.index(0, j) : nullptr;
            auto onePath = [&](int i, int k) { return !path || (path[i].key != 0 && path[i].key == path[k].key); };
            for (int i = 0; i < grid.width; ++i) {
                const bool differsAcross = i + 1 < grid.width && differ(row[i], row[i + 1]) && onePath(i, i + 1);
                const bool differsDown = below && differ(row[i], rowBelow[i]) && onePath(i, i + grid.width);
                if (!differsAcross && !differsDown) continue;
                const bool across = differsAcross && !ruledOut(features, row[i], row[i + 1], currentSurfaces, i, currentSurfaces, i + 1);
                const bool down = differsDown && !ruledOut(features, row[i], rowBelow[i], currentSurfaces, i, nextSurfaces, i);
                // A contour edge of either point's object filed near the point: the pair may hold a contour.
                const bool contourNear = contours && (contours->near(current->point(i), row[i].object) ||
                                                      (differsAcross && contours->near(current->point(i), row[i + 1].object)) ||
                                                      (differsDown && contours->near(current->point(i), rowBelow[i].object)));
                const ContourEdges* nearby = contourNear ? contours : nullptr;
                if (across || (differsAcross && nearby))
                    traced += findCrossing(features, *current, i, *current, i + 1, grid.across[std::size_t(j)], i, across, nearby, paths);
                if (down || (differsDown && nearby))
                    traced += findCrossing(features, *current, i, *next, i, grid.down[std::size_t(j)], i, down, nearby, paths);
            }
            std::swap(current, next);
            std::swap(currentSurfaces, nextSurfaces);
        }
        rays += traced;
    });
}

}  // namespace

bool featureLinesUseRecords(const Scene& scene) {
    if (!sceneDrawsLines(scene) || scene.image.samples % 2 == 0) return false;
    for (const SceneObject& object : scene.objects)
        for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot) {
            const LineStyle& style = scene.lineStyleOf(object, slot);
            if (style.enabled && style.quality > 1) return false;
        }
    return true;
}

void drawFeatureLines(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera, Framebuffer& fb,
                      bool keepPlanes, const RenderOptions& options, LineStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const LineFeatures features(scene, traced, camera, fb.height);
    if (!features.anyEnabled()) {
        fb.lineStrength = {};
        fb.lineKind = {};
        return;
    }
    const std::size_t pixels = std::size_t(fb.width) * std::size_t(fb.height);
    if (keepPlanes) {
        allocatePlane(fb.lineStrength, pixels);
        allocatePlane(fb.lineKind, pixels);
    } else {
        fb.lineStrength = {};
        fb.lineKind = {};
    }

    LineGrid grid, reflected;  // reflected: the second grid, of lines in mirrors and glass
    grid.quality = features.quality();
    grid.width = fb.width * grid.quality;
    grid.height = fb.height * grid.quality;
    const bool fromRecords = grid.quality == 1 && fb.lineHits.size() == pixels && featureLinesUseRecords(scene);
    std::atomic<std::size_t> rays{0};
    try {
        if (fromRecords)
            grid.hits = fb.lineHits.data();
        else
            traceGrid(grid, features, rays, options, guardedWindow(scene, options.window));
        // Contour edges only where some style draws them: otherwise the pass is what it was.
        std::unique_ptr<ContourEdges> contours;
        for (std::uint32_t object = 0; object < features.objectCount(); ++object)
            if (features.objectDraws(object, kLineContour)) {
                contours = std::make_unique<ContourEdges>(traced, features, fb.width, fb.height, grid.quality);
                break;
            }
        findCrossings(grid, features, contours && contours->any() ? contours.get() : nullptr, rays, options);
        checkCancel(options);
        dropShortStrokes(grid, features);
        // The lines mirrors and glass show first (reflected_lines.hpp), into planes of their own:
        // the primary lines are drawn over them, each pixel's planes keep the stronger.
        const LinePaths paths(scene, traced, features);
        std::vector<float> reflectedStrength;
        std::vector<std::uint8_t> reflectedKind;
        if (paths.any()) {
            traceReflectedGrid(grid, paths, reflected, rays, options);
            findCrossings(reflected, features, nullptr, rays, options, &paths);
            checkCancel(options);
            dropShortStrokes(reflected, features);
            if (keepPlanes) {
                allocatePlane(reflectedStrength, pixels);
                allocatePlane(reflectedKind, pixels);
                std::swap(fb.lineStrength, reflectedStrength);
                std::swap(fb.lineKind, reflectedKind);
            }
            drawLineCoverage(reflected, features, fb, keepPlanes, scene.image.alpha, options);
            if (keepPlanes) {
                std::swap(fb.lineStrength, reflectedStrength);
                std::swap(fb.lineKind, reflectedKind);
            }
        }
        drawLineCoverage(grid, features, fb, keepPlanes, scene.image.alpha, options);
        if (!reflectedStrength.empty())
            for (std::size_t k = 0; k < pixels; ++k)
                if (reflectedStrength[k] > fb.lineStrength[k]) fb.lineStrength[k] = reflectedStrength[k], fb.lineKind[k] = reflectedKind[k];
    } catch (const LinesCancelled&) {
        throw Error("render interrupted");
    }
    if (stats) {
        stats->rays = rays;
        stats->crossings = 0;
        for (const CrossingRow& row : grid.across) stats->crossings += row.size();
        for (const CrossingRow& row : grid.down) stats->crossings += row.size();
        for (const CrossingRow& row : reflected.across) stats->crossings += row.size();
        for (const CrossingRow& row : reflected.down) stats->crossings += row.size();
        stats->seconds = secondsSince(start);
    }
}

}  // namespace celray
