#pragma once
// The comparison's arithmetic: given the two images and what each back end knows per pixel (the
// tracer's PixelRecord, the raster's probe pass), the metrics and one PixelClass per pixel. Pure
// functions of their inputs, so a test can feed them hand-made images.
#include <vector>

#include <celray/compare_metrics.hpp>
#include <celray/image.hpp>
#include <celray/mesh.hpp>
#include "toon/image/framebuffer.hpp"
#include "toon/raster/raster_renderer.hpp"

namespace celray {

// report.json's and report.html's name of a BandCategory row or column ("background", ...).
const char* bandCategoryName(int category);

// Images are RGB8 of the same size; records and probe hold one entry per pixel. meshes[i] is the
// mesh of object i (the traced scene's), used to tell whether two triangles touch; without it two
// triangles of one object count as touching only where each side sees the other's triangle next to
// the pixel. lineStrength is the traced Framebuffer's (empty when it drew no feature lines): a
// differing pixel under a line is class Line. Throws Error on mismatched sizes.
PixelAnalysis analyzePixels(const Image8& raster, const raster::RasterProbe& probe, const Image8& trace,
                            const std::vector<PixelRecord>& records, const AnalysisSettings& settings,
                            const std::vector<const TriangleMesh*>& meshes = {},
                            const std::vector<float>& lineStrength = {},
                            const std::vector<std::uint8_t>& layered = {});

}  // namespace celray
