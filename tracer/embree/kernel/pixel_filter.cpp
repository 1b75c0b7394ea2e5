#include "tracer/embree/kernel/pixel_filter.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "toon/base/fresh_memory.hpp"

namespace celray {

void allocateSamples(SampleBuffer& buffer, int width, int height, int samples) {
    buffer.width = width * samples;
    buffer.height = height * samples;
    buffer.samples = samples;
    allocatePlane(buffer.values, std::size_t(buffer.width) * std::size_t(buffer.height));
}

namespace {

// One pixel's filtered value along one axis: `count` values `stride` apart starting at sample
// `start` (its first own sample + taps.first), those outside [0, limit) left out and the weight
// normalised over the rest.
glm::vec4 filterRun(const FilterTaps& taps, const glm::vec4* line, int start, int limit, std::size_t stride) {
    const int count = int(taps.weights.size());
    const int begin = std::max(0, -start), end = std::min(count, limit - start);
    glm::vec4 sum(0.0f);
    float total = 0.0f;
    for (int k = begin; k < end; ++k) {
        const float w = taps.weights[std::size_t(k)];
        sum += line[std::size_t(start + k) * stride] * w;
        total += w;
    }
    return sum / total;  // total > 0: every filter weighs the pixel's own samples (width >= 1)
}

}  // namespace

void resolveFilter(const PixelFilter& filter, const SampleBuffer& buffer, Framebuffer& out, const PixelWindow& window) {
    const int s = buffer.samples;
    const FilterTaps taps = filterTaps(filter, s);
    const int width = out.width, height = out.height;
    const PixelWindow w = window.empty() ? PixelWindow{0, 0, width, height} : window;
    // The sample rows the window's pixels read.
    const int firstRow = std::max(0, w.y0 * s + taps.first);
    const int endRow = std::min(buffer.height, (w.y1 - 1) * s + taps.first + int(taps.weights.size()));
    // Horizontal: every row of samples to output columns.
    std::vector<glm::vec4> rows;
    allocatePlane(rows, std::size_t(width) * std::size_t(buffer.height));
    tbb::parallel_for(firstRow, endRow, [&](int row) {
        const glm::vec4* line = &buffer.values[std::size_t(row) * std::size_t(buffer.width)];
        glm::vec4* dst = &rows[std::size_t(row) * std::size_t(width)];
        for (int x = w.x0; x < w.x1; ++x) dst[x] = filterRun(taps, line, x * s + taps.first, buffer.width, 1);
    });
    // Vertical: columns of those rows to output pixels.
    tbb::parallel_for(w.y0, w.y1, [&](int y) {
        for (int x = w.x0; x < w.x1; ++x)
            out.color[out.index(x, y)] = filterRun(taps, &rows[std::size_t(x)], y * s + taps.first, buffer.height, std::size_t(width));
    });
}

}  // namespace celray
