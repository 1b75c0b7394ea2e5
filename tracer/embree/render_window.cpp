// The guard band of a windowed render (RenderOptions::window): what each stage reads beyond a
// pixel, so a tile traced with it holds the whole render's pixels bit for bit.
#include <algorithm>
#include <cmath>

#include <celray/trace.hpp>

namespace celray {

namespace {

int ceilPixels(double value) { return int(std::ceil(std::min(value, 1e7))); }

}  // namespace

int renderGuard(const Scene& scene) {
    // The filter's support is its diameter: a pixel reads the samples within half of it, and the
    // samples of a pixel's neighbour lie up to one pixel further.
    int guard = scene.image.filter.isPixelBox() ? 0 : ceilPixels(0.5 * double(scene.image.filter.width)) + 1;
    int lines = 0;
    auto add = [&](const LineStyle& style) {
        if (!style.enabled) return;
        // A pixel is covered by the band of its nearest segment within half the widest width
        // (+ half a pixel); the segments of a grid cell come from its four corners' hits, and the
        // bisection between them (two cells). Taper and minLength look along a stroke: a stroke
        // longer than either within the band reads the same as the whole stroke, and the band's
        // edge (where the untraced pixels start) is then further from the window than they reach.
        const double reach = 0.5 * double(style.widest()) + 0.5 + 2.0;
        lines = std::max(lines, ceilPixels(reach + std::max(double(style.taper), double(style.minLength))) + 2);
    };
    add(scene.lines);
    for (const SceneObject& object : scene.objects)
        if (object.lines) add(*object.lines);
    // A pixel's colour is its filtered samples with its own line coverage composited over it:
    // the two read their neighbours independently, so the wider reach is the band.
    return std::max(guard, lines);
}

PixelWindow guardedWindow(const Scene& scene, const PixelWindow& window) {
    const int width = scene.image.width, height = scene.image.height;
    if (window.empty()) return PixelWindow{0, 0, width, height};
    const int guard = renderGuard(scene);
    auto grow = [guard](int low, int high, int size, int& outLow, int& outHigh) {
        outLow = std::max(0, int(std::max<long long>(0, (long long)low - guard)));
        outHigh = int(std::min<long long>(size, (long long)high + guard));
        if (outLow > size) outLow = size;
    };
    PixelWindow out;
    grow(window.x0, window.x1, width, out.x0, out.x1);
    grow(window.y0, window.y1, height, out.y0, out.y1);
    return out;
}

}  // namespace celray
