#include "tracer/compare/pixel_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>

#include "toon/shading/toon_shading.hpp"
#include <celray/error.hpp>

namespace celray {

namespace {

struct Surface {
    std::uint32_t object = kNoHit;
    std::uint32_t primitive = kNoHit;
    bool operator==(const Surface& o) const { return object == o.object && primitive == o.primitive; }
};

// One side's per-pixel surfaces, for the neighbourhood tests.
class SurfaceGrid {
public:
    SurfaceGrid(int width, int height) : width_(width), height_(height), cells_(std::size_t(width) * height) {}
    Surface& at(int x, int y) { return cells_[std::size_t(y) * width_ + x]; }
    const Surface& at(int x, int y) const { return cells_[std::size_t(y) * width_ + x]; }

    // Is an object (any triangle of it, or background for kNoHit) seen in the 3x3 block around (x, y)?
    bool objectNear(int x, int y, std::uint32_t object) const {
        return any(x, y, [&](const Surface& s) { return s.object == object; });
    }
    bool surfaceNear(int x, int y, const Surface& surface) const {
        return any(x, y, [&](const Surface& s) { return s == surface; });
    }

private:
    template <typename Predicate>
    bool any(int x, int y, Predicate predicate) const {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx >= 0 && ny >= 0 && nx < width_ && ny < height_ && predicate(at(nx, ny))) return true;
            }
        return false;
    }
    int width_, height_;
    std::vector<Surface> cells_;
};

// Two triangles of one mesh touch when they share a corner position (not just an index: meshes
// with split normals duplicate vertices along creases).
bool trianglesTouch(const std::vector<const TriangleMesh*>& meshes, std::uint32_t object, std::uint32_t a, std::uint32_t b) {
    if (object >= meshes.size() || !meshes[object]) return false;
    const TriangleMesh& mesh = *meshes[object];
    if (a >= mesh.triangles.size() || b >= mesh.triangles.size()) return false;
    const glm::uvec3 ta = mesh.triangles[a], tb = mesh.triangles[b];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (ta[i] == tb[j] || mesh.positions[ta[i]] == mesh.positions[tb[j]]) return true;
    return false;
}

int bandCategory(bool covered, float intensity, const ToonPreset& toon) {
    if (!covered) return int(BandCategory::Background);
    return 1 + int(bandOf(intensity, toon));
}

bool nearThreshold(float value, float threshold, float epsilon) { return std::fabs(value - threshold) <= epsilon; }

// Is either side's value within epsilon of one of its thresholds?
bool nearAny(float traceValue, float rasterValue, bool coveredT, bool coveredR, const std::vector<float>& traceThresholds,
             const std::vector<float>& rasterThresholds, float epsilon) {
    for (float t : traceThresholds)
        if (coveredT && nearThreshold(traceValue, t, epsilon)) return true;
    for (float t : rasterThresholds)
        if (coveredR && nearThreshold(rasterValue, t, epsilon)) return true;
    return false;
}

// The largest change of a traced value to a 4-neighbour on the same object: how much the value
// moves in one pixel here. Half of it is what a sample position off by half a pixel (the raster's
// sub-pixel vertex snapping is far less) changes it by, so a threshold that close is a boundary.
float step(const std::vector<PixelRecord>& records, int x, int y, int width, int height, float PixelRecord::*value) {
    const PixelRecord& centre = records[std::size_t(y) * width + x];
    float largest = 0.0f;
    const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const PixelRecord& n = records[std::size_t(ny) * width + nx];
        if (n.object != centre.object || n.shadowed != centre.shadowed) continue;
        largest = std::max(largest, std::fabs(n.*value - centre.*value));
    }
    return largest;
}

// The intensities where a preset's colour jumps: the seed's two thresholds, or the general model's
// band, highlight and rim edges (toonModelIntensityEdges).
std::vector<float> intensityEdges(const ToonPreset& toon) {
    if (toon.model) return toonModelIntensityEdges(*toon.model);
    return {toon.bandThreshold, toon.highlightThreshold};
}

// The N.V values where it jumps: the silhouette threshold, and the general model's rim edges.
std::vector<float> facingEdges(const ToonPreset& toon) {
    std::vector<float> edges = {silhouetteCutoff(toon)};  // -1, never near, with the N.V line off
    if (toon.model)
        for (float e : toonModelFacingEdges(*toon.model)) edges.push_back(e);
    return edges;
}

double iou(std::size_t a, std::size_t b, std::size_t both) {
    const std::size_t either = a + b - both;
    return either == 0 ? 1.0 : double(both) / double(either);
}

}  // namespace

const char* bandCategoryName(int category) {
    static const char* names[] = {"background", "low", "mid", "highlight"};
    return category >= 0 && category < kBandCategoryCount ? names[category] : "?";
}

PixelAnalysis analyzePixels(const Image8& raster, const raster::RasterProbe& probe, const Image8& trace,
                            const std::vector<PixelRecord>& records, const AnalysisSettings& settings,
                            const std::vector<const TriangleMesh*>& meshes, const std::vector<float>& lineStrength,
                            const std::vector<std::uint8_t>& layered) {
    const int width = trace.width, height = trace.height;
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (raster.width != width || raster.height != height || probe.width != width || probe.height != height)
        throw Error("compare: the raster image is " + std::to_string(raster.width) + "x" + std::to_string(raster.height) +
                    " and the traced one " + std::to_string(width) + "x" + std::to_string(height));
    if (raster.channels != 3 || trace.channels != 3) throw Error("compare: images must be RGB");
    if (records.size() != n || probe.intensity.size() != n || probe.depth.size() != n)
        throw Error("compare: per-pixel records are missing");
    if (!lineStrength.empty() && lineStrength.size() != n)
        throw Error("compare: the traced line strengths are " + std::to_string(lineStrength.size()) + " values for " +
                    std::to_string(n) + " pixels");

    PixelAnalysis out;
    CompareMetrics& m = out.metrics;
    m.width = width;
    m.height = height;
    m.pixels = n;
    m.tolerance = settings.tolerance;
    out.classes.assign(n, PixelClass::Identical);

    SurfaceGrid traced(width, height), rastered(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            traced.at(x, y) = {records[i].object, records[i].object == kNoHit ? kNoHit : records[i].primitive};
            rastered.at(x, y) = {probe.object[i], probe.object[i] == kNoHit ? kNoHit : probe.primitive[i]};
        }

    const std::vector<float> traceFacing = facingEdges(settings.traceToon), rasterFacing = facingEdges(settings.rasterToon);
    const std::vector<float> traceIntensity = intensityEdges(settings.traceToon), rasterIntensity = intensityEdges(settings.rasterToon);
    double sumAbs = 0.0, sumSquares = 0.0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            const std::uint8_t* r = raster.at(x, y);
            const std::uint8_t* t = trace.at(x, y);
            int maxDiff = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(r[c]) - int(t[c]));
                maxDiff = std::max(maxDiff, d);
                sumAbs += d;
                sumSquares += double(d) * d;
            }
            m.maxAbsDiff = std::max(m.maxAbsDiff, maxDiff);
            m.withinOneLevel += maxDiff <= 1;

            const PixelRecord& record = records[i];
            const Surface& ts = traced.at(x, y);
            const Surface& rs = rastered.at(x, y);
            const bool coveredT = ts.object != kNoHit, coveredR = rs.object != kNoHit;
            m.coveredTrace += coveredT;
            m.coveredRaster += coveredR;
            m.coveredBoth += coveredT && coveredR;
            const bool lineT = coveredT && t[0] == 0 && t[1] == 0 && t[2] == 0;
            const bool lineR = coveredR && r[0] == 0 && r[1] == 0 && r[2] == 0;
            m.lineTrace += lineT;
            m.lineRaster += lineR;
            m.lineBoth += lineT && lineR;
            // How far apart two surfaces' depths may be and still be a tie for the 24-bit buffer here.
            const float depthDelta = std::fabs(record.depth - probe.depth[i]);
            auto depthBound = [&] {
                return settings.depthTolerance + kDepthSnapFraction * step(records, x, y, width, height, &PixelRecord::depth);
            };
            if (coveredT && ts == rs) {
                m.maxIntensityDelta = std::max(m.maxIntensityDelta, std::fabs(record.intensityUnshadowed - probe.intensity[i]));
                m.maxFacingDelta = std::max(m.maxFacingDelta, std::fabs(record.facing - probe.facing[i]));
                m.maxDepthDelta = std::max(m.maxDepthDelta, depthDelta);
                m.depthBeyondSlack += depthDelta > depthBound() - kDepthUnit;
            }
            m.bandConfusion[bandCategory(coveredR, probe.intensity[i], settings.rasterToon)]
                           [bandCategory(coveredT, record.intensity, settings.traceToon)]++;

            PixelClass& cls = out.classes[i];
            if (maxDiff == 0) {
                cls = PixelClass::Identical;
            } else if (maxDiff <= settings.tolerance) {
                cls = PixelClass::Rounding;
            } else if (!(ts == rs) &&
                       (ts.object != rs.object
                            // Another object (or background): the edge between them moved by less than a pixel.
                            ? traced.objectNear(x, y, rs.object) && rastered.objectNear(x, y, ts.object)
                            // Another triangle of the same object: the pixel centre is on their shared
                            // edge or vertex (sub-pixel triangles may be seen by one side only).
                            : trianglesTouch(meshes, ts.object, ts.primitive, rs.primitive) ||
                                  (traced.surfaceNear(x, y, rs) && rastered.surfaceNear(x, y, ts)))) {
                cls = PixelClass::CoverageEdge;
            } else if (coveredT && coveredR && !(ts == rs) && depthDelta <= depthBound()) {
                // Two surfaces the depth buffer cannot order: a depth test tie or a last-bit
                // difference picked one on each side (background is no surface: it has no depth).
                cls = PixelClass::DepthPrecision;
            } else if (!lineStrength.empty() && lineStrength[i] > 0.0f) {
                cls = PixelClass::Line;
            } else if (record.reflected) {
                cls = PixelClass::MirrorGlass;
            } else if (record.shadowed) {
                cls = PixelClass::Shadow;
            } else if (record.occluded) {
                cls = PixelClass::AmbientOcclusion;
            } else if (nearAny(record.facing, probe.facing[i], coveredT, coveredR, traceFacing, rasterFacing,
                               settings.silhouetteEpsilon + 0.5f * step(records, x, y, width, height, &PixelRecord::facing))) {
                cls = PixelClass::SilhouetteBoundary;
            } else if (nearAny(record.intensity, probe.intensity[i], coveredT, coveredR, traceIntensity, rasterIntensity,
                               settings.bandEpsilon + 0.5f * step(records, x, y, width, height, &PixelRecord::intensity))) {
                cls = PixelClass::BandBoundary;
            } else if (record.textured && ts == rs &&
                       bandCategory(coveredT, record.intensity, settings.traceToon) ==
                           bandCategory(coveredR, probe.intensity[i], settings.rasterToon)) {
                // Same surface, same band: only the texture's filtered colour can differ.
                cls = PixelClass::Texture;
            } else if (!layered.empty() && layered[i]) {
                cls = PixelClass::TransparentLayers;
            } else {
                cls = PixelClass::Unexplained;
            }
            m.classCounts[static_cast<int>(cls)]++;
        }
    }
    m.identical = m.count(PixelClass::Identical);
    m.meanAbsDiff = n ? sumAbs / (3.0 * double(n)) : 0.0;
    const double mse = n ? sumSquares / (3.0 * double(n)) : 0.0;
    m.psnr = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    m.coverageIoU = iou(m.coveredRaster, m.coveredTrace, m.coveredBoth);
    m.silhouetteIoU = iou(m.lineRaster, m.lineTrace, m.lineBoth);
    return out;
}

}  // namespace celray
