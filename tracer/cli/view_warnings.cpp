#include "tracer/cli/view_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>

#include "tracer/embree/view_check.hpp"

namespace celray::cli {

namespace {

std::uint8_t byte(float value) { return std::uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f)); }

std::vector<std::string> warningsFor(const Scene& scene, const TraceScene& traced, bool showsGeometry);

}  // namespace

std::vector<std::string> viewWarnings(const Scene& scene, const TraceScene& traced, const Image& image) {
    const bool covered = std::any_of(image.color.begin(), image.color.end(), [](const glm::vec4& c) { return c.a > 0.0f; });
    return warningsFor(scene, traced, covered);
}

std::vector<std::string> viewWarnings(const Scene& scene, const TraceScene& traced, const Image8& raster) {
    const std::uint8_t background[3] = {byte(scene.image.background.r), byte(scene.image.background.g), byte(scene.image.background.b)};
    const std::size_t channels = std::size_t(raster.channels);
    bool differs = false;
    for (std::size_t i = 0; i < raster.pixels.size() && !differs; ++i)
        if (i % channels < 3) differs = raster.pixels[i] != background[i % channels];
    return warningsFor(scene, traced, differs);
}

namespace {

std::vector<std::string> warningsFor(const Scene& scene, const TraceScene& traced, bool showsGeometry) {
    std::vector<std::string> warnings;
    const ViewSamples samples = sampleView(scene, traced);
    // Both must agree: a raster frame of black outline on a black background looks empty.
    if (!showsGeometry && samples.total.covered == 0) {
        warnings.push_back(scene.source + ": nothing in view: no pixel sees any geometry (it is outside the view, beyond near "
                                          "and far, or seen exactly edge-on), so the image is only background");
        return warnings;
    }

    // Per mesh file: objects sharing a mesh are one thing to the user, the file they would fix.
    std::map<const TriangleMesh*, ViewCounts> perMesh;
    std::vector<const TriangleMesh*> order;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const TriangleMesh* mesh = scene.objects[i].mesh.get();
        if (!perMesh.count(mesh)) order.push_back(mesh);
        ViewCounts& counts = perMesh[mesh];
        counts.covered += samples.objects[i].covered;
        counts.backFacing += samples.objects[i].backFacing;
        counts.silhouette += samples.objects[i].silhouette;
    }
    bool inward = false;
    for (const TriangleMesh* mesh : order) {
        const ViewCounts& counts = perMesh[mesh];
        if (counts.covered == 0 || 2 * counts.backFacing <= counts.covered) continue;
        inward = true;
        warnings.push_back(mesh->source + ": most of what the camera sees faces away (N·V < 0), so the seed shader draws it "
                                          "black: the mesh is probably wound inward; try --flip-normals");
    }
    if (!inward && samples.total.covered > 0 && samples.total.silhouette == samples.total.covered) {
        std::ostringstream threshold;
        threshold << scene.toon.silhouetteThreshold;
        warnings.push_back(scene.source + ": everything is at the silhouette threshold: an edge-on view (every visible point has "
                                          "max(0, N·V) <= " + threshold.str() + "), so the image is only black outline");
    }
    return warnings;
}

}  // namespace

}  // namespace celray::cli
