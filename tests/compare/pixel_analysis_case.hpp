#pragma once
// A hand-made comparison input for the per-pixel rules' tests: both images mid grey on object 0,
// triangle 0, far from every threshold; a test changes single pixels.
#include <vector>

#include "tracer/compare/pixel_analysis.hpp"

namespace celray::testing {

// A W x H case: both images mid grey on object 0 triangle 0, intensity 0.5, facing 0.8 (mid band,
// far from every threshold), depth 0.5; tests then change single pixels.
struct Case {
    int width, height;
    Image8 raster, trace;
    std::vector<PixelRecord> records;
    raster::RasterProbe probe;

    Case(int w, int h) : width(w), height(h) {
        for (Image8* image : {&raster, &trace}) {
            image->width = w;
            image->height = h;
            image->channels = 3;
            image->pixels.assign(std::size_t(w) * h * 3, 128);
        }
        PixelRecord r;
        r.object = 0;
        r.primitive = 0;
        r.intensity = r.intensityUnshadowed = 0.5f;
        r.facing = 0.8f;
        r.band = ToonBand::Mid;
        r.depth = 0.5f;
        records.assign(std::size_t(w) * h, r);
        probe.width = w;
        probe.height = h;
        probe.intensity.assign(records.size(), 0.5f);
        probe.facing.assign(records.size(), 0.8f);
        probe.depth.assign(records.size(), 0.5f);
        probe.object.assign(records.size(), 0);
        probe.primitive.assign(records.size(), 0);
    }
    std::size_t at(int x, int y) const { return std::size_t(y) * width + x; }
    void setRaster(int x, int y, int v) { for (int c = 0; c < 3; ++c) raster.pixels[at(x, y) * 3 + c] = std::uint8_t(v); }
    void setTrace(int x, int y, int v) { for (int c = 0; c < 3; ++c) trace.pixels[at(x, y) * 3 + c] = std::uint8_t(v); }
    void traceBackground(int x, int y) { records[at(x, y)] = PixelRecord{}; }
    void rasterBackground(int x, int y) {
        probe.object[at(x, y)] = probe.primitive[at(x, y)] = kNoHit;
        probe.depth[at(x, y)] = 1.0f;
    }

    PixelAnalysis run(AnalysisSettings settings = {}) const { return analyzePixels(raster, probe, trace, records, settings); }
    PixelAnalysis analyze(const std::vector<const TriangleMesh*>& meshes) const {
        return analyzePixels(raster, probe, trace, records, AnalysisSettings{}, meshes);
    }
    PixelClass classAt(int x, int y, AnalysisSettings settings = {}) const { return run(settings).classes[at(x, y)]; }
};

}  // namespace celray::testing
