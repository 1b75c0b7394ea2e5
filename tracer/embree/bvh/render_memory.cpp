#include "tracer/embree/bvh/render_memory.hpp"

#include <string>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "toon/scene/memory_limit.hpp"
#include <map>

#include "toon/mesh/repair/joined_edges.hpp"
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
// Per triangle of a mesh whose style draws creases or contours: the welded adjacency kept with
// the traced mesh (three neighbours and the smooth bits); with contours also its joined edges,
// about 1.5 a triangle, each with its place in the Morton order and that sort's key while it is
// built, the face normals and the patches (joined_edges.hpp).
constexpr double kAdjacencyBytesPerTriangle = 3 * sizeof(std::uint32_t) + 1;
constexpr double kJoinedEdgeBytesPerTriangle =
    1.5 * (sizeof(JoinedEdge) + sizeof(std::uint32_t) + sizeof(std::uint64_t) + double(sizeof(JoinedEdgeCluster)) / kJoinedEdgeCluster) +
    sizeof(glm::vec3);
}  // namespace

std::size_t lineTopologyBytes(const Scene& scene) {
    if (!sceneDrawsLines(scene)) return 0;
    std::map<const TriangleMesh*, std::uint8_t> kindsOf;  // each distinct mesh once, whatever its instances
    for (const SceneObject& object : scene.objects) {
        std::uint8_t kinds = 0;
        for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot) {
            const LineStyle& style = scene.lineStyleOf(object, slot);
            if (style.enabled) kinds = std::uint8_t(kinds | style.kinds);
        }
        if (object.mesh && (kinds & (kLineCrease | kLineContour))) kindsOf[object.mesh.get()] |= kinds;
    }
    double bytes = 0.0;
    for (const auto& [mesh, kinds] : kindsOf)
        bytes += double(mesh->triangleCount()) * (kAdjacencyBytesPerTriangle + ((kinds & kLineContour) ? kJoinedEdgeBytesPerTriangle : 0.0));
    return bytes < 1.8e19 ? std::size_t(bytes) : SIZE_MAX;
}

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
    const double topology = double(lineTopologyBytes(scene));
    const double need = double(s.geometryBytes) + planes + topology;
    if (need <= double(s.memoryLimit.bytes)) return;
    throw fileError(scene.source, "the scene needs about " + humanBytes(need) + " to trace (" + std::to_string(scene.objects.size()) +
                                      " objects, " + std::to_string(s.bvhTriangles) + " triangles in the BVH, " +
                                      std::to_string(s.instanceCount) + " instances; " + humanBytes(planes) + " of it the " +
                                      std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) + " image at " +
                                      std::to_string(scene.image.samples) + "x" + std::to_string(scene.image.samples) + " samples" +
                                      (withPasses ? " with its passes" : "") +
                                      (topology > 0.0 ? ", " + humanBytes(topology) + " the meshes' topology for crease and contour lines" : std::string()) +
                                      "), more than " + s.memoryLimit.what + ", " +
                                      humanBytes(double(s.memoryLimit.bytes)) +
                                      "; set CELRAY_MEMORY_LIMIT (e.g. CELRAY_MEMORY_LIMIT=64G) to allow more");
}

}  // namespace celray
