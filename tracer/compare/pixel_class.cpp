#include <celray/compare_metrics.hpp>

namespace celray {

const PixelClassInfo& pixelClassInfo(PixelClass c) {
    static const std::array<PixelClassInfo, kPixelClassCount> table = {{
        {"identical", "identical", "all three 8-bit channels equal", {0, 0, 0}},
        {"rounding", "rounding", "no channel differs by more than the tolerance: last-bit float differences in the 8-bit rounding",
         {40, 130, 130}},
        {"coverage_edge", "coverage edge",
         "a different triangle, object or background at this pixel, with each side's surface within one pixel in the other image",
         {255, 200, 0}},
        {"depth_precision", "depth precision",
         "another surface at this pixel, within the 24-bit depth buffer's precision of the other side's (z-fighting, "
         "surfaces that cross)",
         {110, 220, 60}},
        {"line", "line", "the tracer drew a feature line over this pixel; the raster version draws none", {150, 95, 45}},
        {"shadow", "shadow", "the tracer's shadow ray found the light blocked; the raster program casts no shadows",
         {70, 110, 255}},
        {"ambient_occlusion", "ambient occlusion (trace only)",
         "the tracer's stepped ambient occlusion (toon.ao) darkened this point; the raster program traces no occlusion rays",
         {130, 60, 200}},
        {"mirror_glass", "mirror or glass (trace only)",
         "a mirror or glass material's bounce rays replaced part of the traced colour; the raster program draws the toon colour alone",
         {200, 200, 255}},
        {"silhouette_boundary", "silhouette boundary", "N.V within epsilon of the silhouette threshold (or of the general toon model's rim edge) in either back end",
         {255, 0, 255}},
        {"band_boundary", "band boundary", "the intensity within epsilon of a band threshold (the general toon model's band, highlight and lit-side edges) in either back end", {0, 230, 255}},
        {"texture", "texture",
         "the tracer sampled a texture here and both sides see the same triangle: the two back ends filter the "
         "texture differently (OpenImageIO's trilinear lookup and MIP levels against OpenGL's)",
         {255, 150, 200}},
        {"transparent_layers", "transparent layers",
         "the first surface here is semi-transparent (material opacity < 1) in either back end: the colour blends what lies "
         "behind it, whose bands, edges and shadows no record holds, and the raster blends its triangles sorted back to front "
         "by their centroids where the tracer orders each pixel's layers exactly (they differ where semi-transparent "
         "triangles intersect or overlap out of centroid order)",
         {255, 255, 150}},
        {"unexplained", "unexplained", "none of the above: the two pictures really disagree here", {255, 0, 0}},
    }};
    return table[static_cast<int>(c)];
}

}  // namespace celray
