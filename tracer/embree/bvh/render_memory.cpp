#include "tracer/embree/bvh/render_memory.hpp"

#include <string>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "toon/scene/memory_limit.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/line_features.hpp"

namespace celray {

namespace {
// Per pixel of a render: the framebuffer (framebufferBytes), the 8-bit or float copy the image
// writer encodes (4 floats at most), and with lines the pass's pixel-centre hits (16), strength
// (4) and kind (1).
constexpr double kOutputBytesPerPixel = 4 * sizeof(float);
constexpr double kLineBytesPerPixel = 16 + sizeof(float) + 1;
// Per sample of the passes' render: the object and primitive ids (aov_samples.hpp). Per pixel:
// its depth, normal and intensity floats and band and shadow bytes, then the pass planes, floats:
// R G B A, band, line and its five kinds, shadow, objectId, materialId, and two Cryptomatte
// passes of three RGBA layers.
constexpr double kPassBytesPerSample = 2 * sizeof(std::uint32_t);
constexpr double kPassSampleBytesPerPixel = 5 * sizeof(float) + 2;
constexpr double kPassPlanes = 4 + 1 + 1 + 5 + 1 + 1 + 1 + 2 * 12;
}  // namespace

std::size_t renderPlaneBytes(const Scene& scene, bool withPasses) {
    const double pixels = double(scene.image.width) * double(scene.image.height);
    const double s = double(scene.image.samples);
    double bytes = double(framebufferBytes(scene.image.width, scene.image.height)) + pixels * kOutputBytesPerPixel;
    if (sceneDrawsLines(scene)) bytes += pixels * kLineBytesPerPixel;
    // A filter wider than the pixel keeps every sample, then each row filtered (pixel_filter.hpp).
    if (!scene.image.filter.isPixelBox()) bytes += pixels * s * s * sizeof(glm::vec4) + pixels * s * sizeof(glm::vec4);
    if (withPasses) bytes += pixels * s * s * kPassBytesPerSample + pixels * (kPassSampleBytesPerPixel + kPassPlanes * sizeof(float));
    return bytes < 1.8e19 ? std::size_t(bytes) : SIZE_MAX;
}

void checkRenderMemory(const Scene& scene, const TraceScene& traced, bool withPasses) {
    const TraceScene::Impl& s = TraceSceneAccess::impl(traced);
    checkTracedScene(scene, s);
    const double planes = double(renderPlaneBytes(scene, withPasses));
    const double need = double(s.geometryBytes) + planes;
    if (need <= double(s.memoryLimit.bytes)) return;
    throw fileError(scene.source, "the scene needs about " + humanBytes(need) + " to trace (" + std::to_string(scene.objects.size()) +
                                      " objects, " + std::to_string(s.bvhTriangles) + " triangles in the BVH, " +
                                      std::to_string(s.instanceCount) + " instances; " + humanBytes(planes) + " of it the " +
                                      std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) + " image at " +
                                      std::to_string(scene.image.samples) + "x" + std::to_string(scene.image.samples) + " samples" +
                                      (withPasses ? " with its passes" : "") + "), more than " + s.memoryLimit.what + ", " +
                                      humanBytes(double(s.memoryLimit.bytes)) +
                                      "; set CELRAY_MEMORY_LIMIT (e.g. CELRAY_MEMORY_LIMIT=64G) to allow more");
}

}  // namespace celray
