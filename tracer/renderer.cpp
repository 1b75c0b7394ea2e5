#include "tracer/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <numeric>

#include <pmmintrin.h>
#include <sys/mman.h>
#include <xmmintrin.h>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "tracer/scene/error.hpp"
#include "tracer/tile_kernel.hpp"

namespace celray {

namespace {

// Denormals slow Embree's traversal; every worker gets the same mode, so results do not depend on
// which thread ran a tile.
void setFlushToZero() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

std::vector<int> tileOrder(int tiles, bool shuffle) {
    std::vector<int> order(static_cast<std::size_t>(tiles));
    std::iota(order.begin(), order.end(), 0);
    if (shuffle) {
        // A fixed permutation (multiplicative stride coprime with the count) rather than a random one.
        const int stride = 7919;
        for (int i = 0; i < tiles; ++i) order[std::size_t(i)] = int((long long)(i) * stride % tiles);
        if (std::gcd(stride, tiles) != 1) std::reverse(order.begin(), order.end());
    }
    return order;
}

class ProgressReporter {
public:
    ProgressReporter(const std::function<void(double)>& callback, int total) : callback_(callback), total_(total) {}
    void tileDone() {
        if (!callback_) return;
        const int done = ++done_;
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
    std::atomic<int> done_{0};
    std::mutex mutex_;
    int lastPercent_ = -1;
};

// A 1080p colour buffer is 32 MiB of fresh pages; faulting them in 2 MiB pieces instead of 4 KiB
// ones costs a fraction of the time (the first touch of new memory is dear on virtual machines).
// The vector is reserved, advised, then zero-filled as Framebuffer's constructor would.
void allocateFramebuffer(Framebuffer& fb, int width, int height, bool withRecords) {
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    fb = Framebuffer();
    fb.width = width;
    fb.height = height;
    fb.color.reserve(pixels);
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(fb.color.data());
    const std::uintptr_t end = begin + pixels * sizeof(glm::vec4);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // advice only
#endif
    fb.color.resize(pixels);
    if (withRecords) fb.records.resize(pixels);
}

}  // namespace

Framebuffer render(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    Framebuffer framebuffer;
    allocateFramebuffer(framebuffer, scene.image.width, scene.image.height, options.keepRecords);
    renderInto(scene, traced, options, framebuffer, stats);
    if (stats) stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return framebuffer;
}

void renderInto(const Scene& scene, const TraceScene& traced, const RenderOptions& options, Framebuffer& framebuffer,
                RenderStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const int width = scene.image.width, height = scene.image.height;
    if (framebuffer.width != width || framebuffer.height != height ||
        framebuffer.color.size() != std::size_t(width) * std::size_t(height) ||
        framebuffer.records.empty() != !options.keepRecords)
        allocateFramebuffer(framebuffer, width, height, options.keepRecords);
    const RayCamera camera(scene.camera, width, height);
    const ShadingContext context =
        makeShadingContext(scene, traced.impl(), camera, options.shadows, options.clampSamples, options.keepRecords);

    const int originX = tileOrigin(framebuffer);
    const int tilesX = (width - originX + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    const std::vector<int> order = tileOrder(tilesX * tilesY, options.shuffleTiles);
    ProgressReporter progress(options.progress, tilesX * tilesY);
    std::atomic<std::size_t> primary{0}, shadow{0};
    std::atomic<bool> stopped{false};

    const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
            setFlushToZero();
            TileCounters counters;
            TileRenderer tiles(context, framebuffer, counters);
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                    stopped = true;
                    return;
                }
                const int tile = order[i];
                tiles.add(originX + (tile % tilesX) * kTileSize, (tile / tilesX) * kTileSize);
                progress.tileDone();
            }
            tiles.finish();
            primary += counters.primaryRays;
            shadow += counters.shadowRays;
        });
    });
    if (stopped) throw Error("render interrupted");
    if (stats) {
        stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats->primaryRays = primary;
        stats->shadowRays = shadow;
    }
}

}  // namespace celray
