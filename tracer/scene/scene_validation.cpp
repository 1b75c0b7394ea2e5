#include "tracer/scene/scene_validation.hpp"

#include <cmath>
#include <sstream>

#include <unistd.h>

#include "tracer/scene/error.hpp"

namespace celray {

namespace {
constexpr std::size_t kBytesPerPixel = 4 * sizeof(float) /*colour*/ + 2 * sizeof(float) /*intensity, facing*/ +
                                       2 * sizeof(std::uint32_t) /*object, primitive*/ + 1 /*shadowed*/;

std::size_t physicalMemory() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0) return std::size_t(1) << 32;
    return std::size_t(pages) * std::size_t(pageSize);
}

std::string humanBytes(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    int unit = 0;
    while (bytes >= 1024.0 && unit < 4) { bytes /= 1024.0; ++unit; }
    std::ostringstream out;
    out.precision(bytes < 10 ? 2 : 0);
    out << std::fixed << bytes << " " << units[unit];
    return out.str();
}
}  // namespace

std::size_t framebufferBytes(int width, int height) {
    return std::size_t(width) * std::size_t(height) * kBytesPerPixel;
}

void validateImageSettings(const ImageSettings& image, const std::string& source) {
    auto fail = [&](const std::string& what) { throw fileError(source, "image: " + what); };
    if (image.width <= 0 || image.height <= 0)
        fail("width and height must be positive, got " + std::to_string(image.width) + "x" + std::to_string(image.height));
    if (image.width > kMaxImageSide || image.height > kMaxImageSide)
        fail(std::to_string(image.width) + "x" + std::to_string(image.height) + " is larger than the limit of " +
             std::to_string(kMaxImageSide) + " pixels a side");
    if (image.samples < 1 || image.samples > kMaxSamples)
        fail("samples must be in 1.." + std::to_string(kMaxSamples) + ", got " + std::to_string(image.samples));
    const std::size_t need = framebufferBytes(image.width, image.height);
    const std::size_t have = physicalMemory();
    if (need > have / 2)
        fail(std::to_string(image.width) + "x" + std::to_string(image.height) + " needs " + humanBytes(double(need)) +
             " of framebuffer, more than half of this machine's " + humanBytes(double(have)));
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(image.background[c])) fail("background must be finite");
}

void validateScene(const Scene& scene) {
    validateImageSettings(scene.image, scene.source);
    validateCamera(scene.camera, scene.source);
    const glm::vec4& light = scene.light.position;
    for (int c = 0; c < 4; ++c)
        if (!std::isfinite(light[c])) throw fileError(scene.source, "light: position must be finite");
    if (light.w != 0.0f && light.w != 1.0f)
        throw fileError(scene.source, "light: position w must be 1 (a point) or 0 (a direction)");
    const glm::vec3 fromEye = light.w != 0.0f ? glm::vec3(light) - scene.camera.eye : glm::vec3(light);
    const bool directionMatters = scene.toon.lighting == LightingMode::Seed || light.w == 0.0f;
    if (directionMatters && glm::length(fromEye) <= 1e-6f * std::fmax(1.0f, glm::length(scene.camera.eye)))
        throw fileError(scene.source, light.w != 0.0f
                                          ? "light: position is at the camera eye, which leaves the light direction undefined"
                                          : "light: a directional light (w = 0) needs a non-zero direction");
    const ToonPreset& toon = scene.toon;
    if (!(toon.silhouetteThreshold >= 0.0f && toon.silhouetteThreshold < 1.0f))
        throw fileError(scene.source, "toon: silhouetteThreshold must be in [0, 1)");
    if (!(toon.bandThreshold >= 0.0f && toon.bandThreshold < toon.highlightThreshold && toon.highlightThreshold <= 1.0f))
        throw fileError(scene.source, "toon: need 0 <= bandThreshold < highlightThreshold <= 1");
    if (!std::isfinite(toon.midScale) || !std::isfinite(toon.lowScale))
        throw fileError(scene.source, "toon: midScale and lowScale must be finite");
    if (scene.objects.empty()) throw fileError(scene.source, "the scene has no objects");
}

}  // namespace celray
