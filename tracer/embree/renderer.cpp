#include "tracer/embree/renderer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <numeric>

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/embree/lines/feature_lines.hpp"
#include "tracer/embree/bvh/render_memory.hpp"
#include "toon/base/fresh_memory.hpp"
#include "tracer/embree/kernel/tile_kernel.hpp"
#include "tracer/embree/worker_count.hpp"
#include "toon/base/timing.hpp"

namespace celray {

namespace {

// Denormals slow Embree's traversal; every worker gets the same mode, so results do not depend on
// which thread ran a tile.
void setFlushToZero() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

std::vector<int> tileOrder(int tiles, TileOrder kind) {
    std::vector<int> order(static_cast<std::size_t>(tiles));
    std::iota(order.begin(), order.end(), 0);
    if (kind == TileOrder::Scrambled && tiles > 1) {
        // A fixed permutation (a multiplicative stride coprime with the count) rather than a random
        // one, so a failure reproduces. The stride starts at a prime and moves up to the next value
        // coprime with the count, so it is a permutation for every count.
        long long stride = 7919;
        while (std::gcd(stride, (long long)tiles) != 1) ++stride;
        for (int i = 0; i < tiles; ++i) order[std::size_t(i)] = int((long long)(i)*stride % tiles);
    }
    return order;
}

// The tiles are counted by each worker and added to the shared count a batch at a time: a shared
// atomic and a lock taken for every tile bounced their cache line between the cores, about 5 ms of
// a 1080p frame on two. A batch is at most a quarter of a percent, so every percent is still heard.
class ProgressReporter {
public:
    ProgressReporter(const std::function<void(double)>& callback, int total)
        : callback_(callback), total_(total), batch_(std::max(1, total / 400)) {}
    // The number of tiles a worker counts before it reports them.
    int batch() const { return callback_ ? batch_ : std::numeric_limits<int>::max(); }
    void tilesDone(int tiles) {
        if (!callback_ || tiles == 0) return;
        const int done = done_ += tiles;
        const int percent = int(100LL * done / total_);
        std::lock_guard<std::mutex> lock(mutex_);
        if (percent > lastPercent_) {
            lastPercent_ = percent;
            callback_(double(done) / total_);
        }
    }

private:
    const std::function<void(double)>& callback_;
    int total_;
    int batch_;
    std::atomic<int> done_{0};
    std::mutex mutex_;
    int lastPercent_ = -1;
};

// The tiles write every pixel of a whole frame, so its fresh colour plane is left unwritten and
// its pages are first touched, in parallel, by the tiles; a windowed render writes only its
// window's tiles, and the rest of the frame reads as zero.
void allocateFramebuffer(Framebuffer& fb, int width, int height, bool withRecords, bool wholeFrame) {
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    fb = Framebuffer();
    fb.width = width;
    fb.height = height;
    if (wholeFrame)
        allocateUnfilledPlane(fb.color, pixels);
    else
        allocatePlane(fb.color, pixels);
    if (withRecords) fb.records.resize(pixels);
}

// The feature-line pass's pixel-centre hits are scratch of one render, 16 bytes a pixel. Fresh
// pages for them every frame cost more than writing them (on a virtual machine each first touch
// is a fault to the host as well), so the plane of the last render is kept for the next one of
// the same size: one plane per process, taken by one render at a time.
class SparePixelHits {
public:
    using Plane = decltype(Framebuffer::lineHits);
    // Gives `plane` the kept storage when it has none of n elements and the kept one fits.
    void take(Plane& plane, std::size_t n) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (plane.size() != n && spare_.size() == n) plane.swap(spare_);
    }
    // Keeps the plane's storage (`plane` is left empty), in place of any kept before.
    void keep(Plane& plane) {
        Plane old;
        std::lock_guard<std::mutex> lock(mutex_);
        old.swap(spare_);  // freed after the lock is released
        spare_.swap(plane);
    }

private:
    std::mutex mutex_;
    Plane spare_;
};

SparePixelHits& sparePixelHits() {
    static SparePixelHits spare;
    return spare;
}

}  // namespace

Framebuffer renderFramebuffer(const Scene& scene, const TraceScene& traced, const RenderOptions& options,
                              const FramebufferOptions& framebufferOptions, RenderStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    if (!framebufferOptions.aovs) checkRenderMemory(scene, traced, false);  // renderWithAovs checked its own
    Framebuffer framebuffer;  // allocated by renderInto, on the render's threads
    renderInto(scene, traced, options, framebuffer, framebufferOptions, stats);
    if (stats) stats->seconds = secondsSince(start);
    return framebuffer;
}

void renderInto(const Scene& scene, const TraceScene& traced, const RenderOptions& options, Framebuffer& framebuffer,
                const FramebufferOptions& framebufferOptions, RenderStats* stats) {
    // The settings are read at every render and may have changed since the TraceScene was built
    // (a host's next frame); the geometry was checked when it was.
    validateSettings(scene);
    const bool keepRecords = framebufferOptions.keepRecords;
    const auto start = std::chrono::steady_clock::now();
    const int width = scene.image.width, height = scene.image.height;
    tbb::task_arena arena(arenaConcurrency(options.threads));
    if (framebuffer.width != width || framebuffer.height != height ||
        framebuffer.color.size() != std::size_t(width) * std::size_t(height) ||
        framebuffer.records.empty() != !keepRecords)
        arena.execute([&] { allocateFramebuffer(framebuffer, width, height, keepRecords, options.window.empty()); });
    const RayCamera camera(scene.camera, width, height);
    ShadingContext context =
        makeShadingContext(scene, TraceSceneAccess::impl(traced), camera, scene.shadows, options.clampSamples, keepRecords);
    // The line pass starts from the pixel-centre hits when it can (featureLinesUseRecords).
    context.keepIds = featureLinesUseRecords(scene);
    context.aovs = framebufferOptions.aovs;
    if (context.keepIds) {
        sparePixelHits().take(framebuffer.lineHits, framebuffer.color.size());
        allocateUnfilledPlane(framebuffer.lineHits, framebuffer.color.size());  // the tiles write every pixel's
    } else
        framebuffer.lineHits = {};

    SampleBuffer samples;  // only for a filter wider than the pixel's box
    if (!scene.image.filter.isPixelBox()) {
        allocateSamples(samples, width, height, scene.image.samples);
        context.sampleBuffer = &samples;
    }

    const int originX = tileOrigin(framebuffer);
    const int tilesX = (width - originX + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    std::vector<int> order = tileOrder(tilesX * tilesY, framebufferOptions.order);
    if (!options.window.empty()) {
        // A windowed render traces the blocks that meet its guarded window; the pixel-centre hits
        // of the others read as background to the line pass, which the band keeps out of reach.
        const PixelWindow band = guardedWindow(scene, options.window);
        order.erase(std::remove_if(order.begin(), order.end(),
                                   [&](int tile) {
                                       const int x = originX + (tile % tilesX) * kTileSize, y = (tile / tilesX) * kTileSize;
                                       return x + kTileSize <= band.x0 || x >= band.x1 || y + kTileSize <= band.y0 || y >= band.y1;
                                   }),
                    order.end());
        if (context.keepIds) arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, framebuffer.lineHits.size(), 1 << 16), [&](const tbb::blocked_range<std::size_t>& r) {
                std::fill(framebuffer.lineHits.begin() + std::ptrdiff_t(r.begin()), framebuffer.lineHits.begin() + std::ptrdiff_t(r.end()), kNoLineHit);
            });
        });
    }
    ProgressReporter progress(options.progress, int(std::max<std::size_t>(1, order.size())));
    std::atomic<std::size_t> primary{0}, shadow{0}, secondary{0};
    std::atomic<bool> stopped{false};

    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
            setFlushToZero();
            TileCounters counters;
            TileRenderer tiles(context, framebuffer, counters);
            const int batch = progress.batch();
            int unreported = 0;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                    stopped = true;
                    return;
                }
                const int tile = order[i];
                tiles.add(originX + (tile % tilesX) * kTileSize, (tile / tilesX) * kTileSize);
                if (++unreported == batch) {
                    progress.tilesDone(unreported);
                    unreported = 0;
                }
            }
            tiles.finish();
            progress.tilesDone(unreported);
            primary += counters.primaryRays;
            shadow += counters.shadowRays;
            secondary += counters.secondaryRays;
        });
    });
    if (stopped) throw Error("render interrupted");
    // A windowed render resolves the window's pixels alone: nothing reads the filtered colour of another.
    if (context.sampleBuffer) arena.execute([&] { resolveFilter(scene.image.filter, samples, framebuffer, options.window); });
    LineStats lines;
    arena.execute([&] { drawFeatureLines(scene, TraceSceneAccess::impl(traced), camera, framebuffer,
                                                 keepRecords || framebufferOptions.aovs, options, &lines); });
    if (context.keepIds) sparePixelHits().keep(framebuffer.lineHits);  // read by nothing after the pass
    if (stats) {
        stats->lineRays = lines.rays;
        stats->lineSeconds = lines.seconds;
        stats->seconds = secondsSince(start);
        stats->primaryRays = primary;
        stats->shadowRays = shadow;
        stats->secondaryRays = secondary;
    }
}

Image render(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats) {
    return renderFramebuffer(scene, traced, options, {}, stats).takeImage();
}

Image render(const Scene& scene, const RenderOptions& options) {
    validateScene(scene);
    const TraceScene traced(scene);
    return render(scene, traced, options);
}

}  // namespace celray
