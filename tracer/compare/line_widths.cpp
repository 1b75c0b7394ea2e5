#include "tracer/compare/line_widths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/glm.hpp>

#include <celray/error.hpp>

namespace celray {

namespace {

constexpr float kHalf = 0.5f;
// A line of darkness exactly one half (a 1-pixel band centred on a pixel boundary) reads a hair
// below it between pixel centres in float: that is not its far side.
constexpr float kPlateauSlack = 1e-4f;
// A seed's edge direction is fitted to the seeds on the same edge within kFitRadius pixels: the
// half-darkness isoline over a few pixels, which follows a binary mask's staircase on average where
// a gradient at one point turns with every step. Seeds of the line's other edge are told apart by
// their gradient, which points the other way.
constexpr float kFitRadius = 3.0f;
constexpr int kFitMinimumSeeds = 3;
// March steps in pixels: the search for the opposite crossing, and the integral (finer, so the
// trapezoid rule follows the bilinear surface's kinks closely).
constexpr float kChordStep = 1.0f / 8.0f;
constexpr float kIntegralStep = 1.0f / 32.0f;
// A line's foot: where its darkness has fallen to nothing or starts rising again (the next line).
// A foot darker than kIsolatedFoot means two lines touch: no width of one line there.
constexpr float kNothing = 1e-4f;
constexpr float kIsolatedFoot = 0.25f;
// A march goes across a line where the darkness gradient at both its ends is within about 70
// degrees of it (rising at the seed, falling at the opposite crossing).
constexpr float kFacing = 0.35f;

// Pixel (x, y) covers [x, x+1] x [y, y+1]; its value sits at its centre. Outside the image the
// darkness is 0, and a march that leaves the image has no opposite side.
class DarknessField {
public:
    DarknessField(const std::vector<float>& values, int width, int height) : values_(values), width_(width), height_(height) {}

    float pixel(int x, int y) const {
        if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
        return values_[std::size_t(y) * width_ + x];
    }
    float at(glm::vec2 p) const {
        const float fx = p.x - 0.5f, fy = p.y - 0.5f;
        const float x0 = std::floor(fx), y0 = std::floor(fy);
        const float tx = fx - x0, ty = fy - y0;
        const int x = int(x0), y = int(y0);
        const float top = pixel(x, y) * (1.0f - tx) + pixel(x + 1, y) * tx;
        const float bottom = pixel(x, y + 1) * (1.0f - tx) + pixel(x + 1, y + 1) * tx;
        return top * (1.0f - ty) + bottom * ty;
    }
    glm::vec2 gradient(glm::vec2 p) const {
        constexpr float h = 0.5f;
        return {at(p + glm::vec2(h, 0.0f)) - at(p - glm::vec2(h, 0.0f)), at(p + glm::vec2(0.0f, h)) - at(p - glm::vec2(0.0f, h))};
    }
    // Between the outermost pixel centres, where the surface is the image's alone.
    bool inside(glm::vec2 p) const {
        return p.x >= 0.5f && p.y >= 0.5f && p.x <= float(width_) - 0.5f && p.y <= float(height_) - 0.5f;
    }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    const std::vector<float>& values_;
    int width_, height_;
};

struct Seed {
    glm::vec2 point;     // on the half-darkness isoline of the bilinear surface
    glm::vec2 gradient;  // of the darkness there, unit length (zero where it is flat)
    bool measured;       // the darkness rises rightward or downward across it
};

// Where the darkness crosses one half between horizontally or vertically adjacent pixels. Those
// where it rises rightward or downward are measured from: one side of every line, each place along
// it once per pixel row or column it crosses. The others help fit the edges' directions.
std::vector<Seed> findSeeds(const DarknessField& field) {
    std::vector<Seed> seeds;
    auto crossing = [&](glm::vec2 from, glm::vec2 step, float a, float b) {
        if ((a >= kHalf) == (b >= kHalf)) return;
        seeds.push_back({from + step * ((kHalf - a) / (b - a)), {}, b > a});
    };
    for (int y = 0; y < field.height(); ++y)
        for (int x = 0; x < field.width(); ++x) {
            const float here = field.pixel(x, y);
            const glm::vec2 centre(x + 0.5f, y + 0.5f);
            if (x + 1 < field.width()) crossing(centre, {1.0f, 0.0f}, here, field.pixel(x + 1, y));
            if (y + 1 < field.height()) crossing(centre, {0.0f, 1.0f}, here, field.pixel(x, y + 1));
        }
    for (Seed& seed : seeds) {
        const glm::vec2 g = field.gradient(seed.point);
        const float length = std::sqrt(glm::dot(g, g));
        if (length > 0.0f) seed.gradient = g / length;
    }
    return seeds;
}

// How far from the seed, along d, the darkness falls below one half again; infinite when it does
// not within maxWidth, leaves the image first, or never rises above one half.
float chord(const DarknessField& field, glm::vec2 seed, glm::vec2 d, float maxWidth) {
    constexpr float kInfinite = std::numeric_limits<float>::infinity();
    float previous = kHalf;
    bool entered = false;
    for (float s = kChordStep; s <= maxWidth + kChordStep; s += kChordStep) {
        const glm::vec2 p = seed + s * d;
        if (!field.inside(p)) return kInfinite;
        const float v = field.at(p);
        if (v < kHalf - kPlateauSlack) {
            if (!entered) return kInfinite;
            const float crossing = s - kChordStep + kChordStep * std::clamp((previous - kHalf) / (previous - v), 0.0f, 1.0f);
            return crossing <= maxWidth ? crossing : kInfinite;
        }
        entered = true;
        previous = v;
    }
    return kInfinite;
}

// The darkness integrated from `from` along d until the line's foot beyond `past` (pixels from
// `from`); the foot's darkness goes to footValue.
float integrateToFoot(const DarknessField& field, glm::vec2 from, glm::vec2 d, float past, float limit, float& footValue) {
    float sum = 0.0f, previous = field.at(from);
    for (float s = kIntegralStep; s <= limit; s += kIntegralStep) {
        const glm::vec2 p = from + s * d;
        const float v = field.inside(p) ? field.at(p) : 0.0f;
        if (s > past && v > previous) {  // rising again: the next line begins
            footValue = previous;
            return sum;
        }
        sum += 0.5f * (previous + v) * kIntegralStep;
        previous = v;
        if (s > past && v <= kNothing) break;
    }
    footValue = previous;
    return sum;
}

// Seeds by the pixel they lie in, to find a seed's neighbours on its edge.
class SeedGrid {
public:
    SeedGrid(const std::vector<Seed>& seeds, int width, int height) : seeds_(seeds), width_(width), height_(height) {
        first_.assign(std::size_t(width) * height + 1, 0);
        for (const Seed& s : seeds) ++first_[cell(s.point) + 1];
        for (std::size_t i = 1; i < first_.size(); ++i) first_[i] += first_[i - 1];
        order_.resize(seeds.size());
        std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
        for (std::size_t i = 0; i < seeds.size(); ++i) order_[next[cell(seeds[i].point)]++] = i;
    }

    // The unit normal of the edge through seeds[index], pointing up its darkness gradient; zero
    // where too few seeds of the edge are near to fit one.
    glm::vec2 edgeNormal(std::size_t index) const {
        const Seed& seed = seeds_[index];
        const int reach = int(std::ceil(kFitRadius));
        const int cx = int(seed.point.x), cy = int(seed.point.y);
        glm::dvec2 sum(0.0);
        double xx = 0.0, xy = 0.0, yy = 0.0;
        int n = 0;
        for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y)
            for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
                const std::size_t c = std::size_t(y) * width_ + x;
                for (std::size_t k = first_[c]; k < first_[c + 1]; ++k) {
                    const Seed& other = seeds_[order_[k]];
                    const glm::vec2 offset = other.point - seed.point;
                    if (glm::dot(offset, offset) > kFitRadius * kFitRadius || glm::dot(other.gradient, seed.gradient) <= 0.0f)
                        continue;
                    sum += glm::dvec2(offset);
                    xx += double(offset.x) * offset.x;
                    xy += double(offset.x) * offset.y;
                    yy += double(offset.y) * offset.y;
                    ++n;
                }
            }
        if (n < kFitMinimumSeeds) return glm::vec2(0.0f);
        const glm::dvec2 mean = sum / double(n);
        xx = xx / n - mean.x * mean.x;
        xy = xy / n - mean.x * mean.y;
        yy = yy / n - mean.y * mean.y;
        // The covariance's principal axis is the edge's tangent; the normal is across it.
        const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
        glm::vec2 normal(float(-std::sin(angle)), float(std::cos(angle)));
        if (glm::dot(normal, seed.gradient) < 0.0f) normal = -normal;
        return normal;
    }

private:
    std::size_t cell(glm::vec2 p) const {
        const int x = std::clamp(int(p.x), 0, width_ - 1), y = std::clamp(int(p.y), 0, height_ - 1);
        return std::size_t(y) * width_ + x;
    }
    const std::vector<Seed>& seeds_;
    int width_, height_;
    std::vector<std::size_t> first_, order_;
};

bool facing(glm::vec2 gradient, glm::vec2 d) {
    const float length = std::sqrt(glm::dot(gradient, gradient));
    return length > 0.0f && glm::dot(gradient, d) >= kFacing * length;
}

// One width sample across the line from a seed along the edge's normal d, or a negative value
// where the line has no consistent opposite side.
float widthAt(const DarknessField& field, const Seed& seed, glm::vec2 d, float maxWidth) {
    if (!facing(seed.gradient, d)) return -1.0f;
    const float across = chord(field, seed.point, d, maxWidth);
    if (!std::isfinite(across) || !facing(-field.gradient(seed.point + across * d), d)) return -1.0f;
    const float footLimit = across + 4.0f;  // a filtered edge's ramp is well under 2 pixels
    float frontFoot = 0.0f, backFoot = 0.0f;
    const float front = integrateToFoot(field, seed.point, d, across, footLimit, frontFoot);
    const float back = integrateToFoot(field, seed.point, -d, 0.0f, footLimit, backFoot);
    if (frontFoot > kIsolatedFoot || backFoot > kIsolatedFoot) return -1.0f;
    return front + back;
}

float percentile(const std::vector<float>& sorted, double q) {
    const double position = q * double(sorted.size() - 1);
    const std::size_t below = std::size_t(std::floor(position));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    const double t = position - double(below);
    return float(sorted[below] * (1.0 - t) + sorted[above] * t);
}

}  // namespace

const char* lineWidthSeriesName(int series) {
    static const char* names[kLineWidthSeriesCount] = {"silhouette", "outline", "crease", "depth", "material"};
    return series >= 0 && series < kLineWidthSeriesCount ? names[series] : "?";
}

LineWidthStats summarizeLineWidths(std::vector<float> samples, std::size_t rejected) {
    LineWidthStats stats;
    stats.rejected = rejected;
    stats.count = samples.size();
    std::sort(samples.begin(), samples.end());
    if (!samples.empty()) {
        stats.median = percentile(samples, 0.5);
        stats.p5 = percentile(samples, 0.05);
        stats.p95 = percentile(samples, 0.95);
        stats.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / double(samples.size());
    }
    stats.samples = std::move(samples);
    return stats;
}

LineWidthStats measureLineWidths(const std::vector<float>& darkness, int width, int height, const LineWidthOptions& options) {
    if (width < 0 || height < 0 || darkness.size() != std::size_t(width) * std::size_t(height))
        throw Error("line widths: the darkness image has " + std::to_string(darkness.size()) + " values for " +
                    std::to_string(width) + "x" + std::to_string(height) + " pixels");
    const DarknessField field(darkness, width, height);
    const std::vector<Seed> seeds = findSeeds(field);
    const SeedGrid grid(seeds, width, height);
    std::vector<std::size_t> measured;
    for (std::size_t i = 0; i < seeds.size(); ++i)
        if (seeds[i].measured) measured.push_back(i);
    // Evenly spaced seeds when there are too many: every stride-th, in scan order.
    const double stride = measured.size() > options.maxSamples && options.maxSamples > 0
                              ? double(measured.size()) / double(options.maxSamples)
                              : 1.0;
    std::vector<float> samples;
    std::size_t rejected = 0;
    for (double k = 0.0; std::size_t(k) < measured.size(); k += stride) {
        const std::size_t index = measured[std::size_t(k)];
        const glm::vec2 normal = grid.edgeNormal(index);
        const float w = normal == glm::vec2(0.0f) ? -1.0f : widthAt(field, seeds[index], normal, options.maxWidth);
        if (w > 0.0f)
            samples.push_back(w);
        else
            ++rejected;
    }
    return summarizeLineWidths(std::move(samples), rejected);
}

LineWidthStats measureLineWidths(const Framebuffer& framebuffer, LineKind kind, const LineWidthOptions& options) {
    if (framebuffer.lineStrength.empty()) return {};
    const std::size_t n = framebuffer.lineStrength.size();
    if (framebuffer.lineKind.size() != n) throw Error("line widths: the framebuffer's line planes differ in size");
    std::vector<float> darkness(n, 0.0f);
    for (std::size_t i = 0; i < n; ++i)
        if (framebuffer.lineKind[i] & kind) darkness[i] = framebuffer.lineStrength[i];
    return measureLineWidths(darkness, framebuffer.width, framebuffer.height, options);
}

LineWidthStats measureSilhouetteWidths(const Framebuffer& framebuffer, const LineWidthOptions& options) {
    if (framebuffer.records.empty()) throw Error("line widths: the framebuffer kept no per-pixel records for the N.V line");
    std::vector<float> darkness(framebuffer.records.size());
    for (std::size_t i = 0; i < darkness.size(); ++i) darkness[i] = framebuffer.records[i].silhouette ? 1.0f : 0.0f;
    return measureLineWidths(darkness, framebuffer.width, framebuffer.height, options);
}

LineWidthReport measureAllLineWidths(const Framebuffer& framebuffer, const LineWidthOptions& options) {
    LineWidthReport report;
    if (!framebuffer.records.empty()) report[0] = measureSilhouetteWidths(framebuffer, options);
    for (int bit = 0; bit < kLineWidthSeriesCount - 1; ++bit)
        report[bit + 1] = measureLineWidths(framebuffer, LineKind(1u << bit), options);
    return report;
}

}  // namespace celray
