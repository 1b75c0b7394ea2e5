#include <celray/scene_validation.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <sys/resource.h>
#include <unistd.h>

#include <celray/error.hpp>
#include "toon/shading/field_check.hpp"
#include "toon/scene/image_output_names.hpp"
#include "toon/scene/memory_limit.hpp"
#include "toon/scene/scene_overrides.hpp"

namespace celray {

namespace {
constexpr std::size_t kBytesPerPixel = 4 * sizeof(float) /*colour*/ + 2 * sizeof(float) /*intensity, facing*/ +
                                       2 * sizeof(std::uint32_t) /*object, primitive*/ + 1 /*shadowed*/;

std::size_t cgroupLimit() {
    // cgroup v2: the process's own group, then the root of the namespace.
    std::vector<std::string> candidates;
    std::ifstream self("/proc/self/cgroup");
    for (std::string line; std::getline(self, line);)
        if (line.rfind("0::", 0) == 0) candidates.push_back("/sys/fs/cgroup" + line.substr(3) + "/memory.max");
    candidates.push_back("/sys/fs/cgroup/memory.max");
    candidates.push_back("/sys/fs/cgroup/memory/memory.limit_in_bytes");  // cgroup v1
    for (const std::string& file : candidates) {
        std::ifstream in(file);
        unsigned long long value = 0;
        if (in >> value && value > 0) return std::size_t(value);
    }
    return SIZE_MAX;  // "max", or no limit to be found
}
}  // namespace

MemoryLimit availableMemory() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGESIZE);
    MemoryLimit limit{pages > 0 && pageSize > 0 ? std::size_t(pages) * std::size_t(pageSize) : std::size_t(1) << 32,
                      "this machine's memory"};
    struct rlimit address {};
    if (getrlimit(RLIMIT_AS, &address) == 0 && address.rlim_cur != RLIM_INFINITY && std::size_t(address.rlim_cur) < limit.bytes)
        limit = {std::size_t(address.rlim_cur), "the address-space limit (ulimit -v)"};
    const std::size_t group = cgroupLimit();
    if (group < limit.bytes) limit = {group, "the control group's memory limit"};
    return limit;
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
namespace {
std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

float largestCoordinate(const glm::vec3& p) { return std::fmax(std::fabs(p.x), std::fmax(std::fabs(p.y), std::fabs(p.z))); }

struct Bounds {
    glm::vec3 lo{INFINITY}, hi{-INFINITY};
};
Bounds meshBounds(const TriangleMesh& mesh) {
    // Minima and maxima: exact in any order, so the parallel reduction is the serial one.
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.positions.size(), 1 << 15), Bounds{},
        [&](const tbb::blocked_range<std::size_t>& range, Bounds b) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                b.lo = glm::min(b.lo, mesh.positions[v]);
                b.hi = glm::max(b.hi, mesh.positions[v]);
            }
            return b;
        },
        [](Bounds a, const Bounds& b) {
            a.lo = glm::min(a.lo, b.lo);
            a.hi = glm::max(a.hi, b.hi);
            return a;
        });
}

// The largest world coordinate an object reaches: its bounding box's corners under its transform.
float worldExtent(const SceneObject& object, const Bounds& bounds) {
    const glm::vec3 lo = bounds.lo, hi = bounds.hi;
    float extent = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
        const glm::vec4 world = object.model * glm::vec4(p, 1.0f);
        const float e = largestCoordinate(glm::vec3(world));
        extent = std::isfinite(e) ? std::fmax(extent, e) : INFINITY;
    }
    return extent;
}

}  // namespace

void validateGeometry(const Scene& scene) {
    // Each mesh's bounds once, however many objects share it.
    std::unordered_map<const TriangleMesh*, Bounds> bounds;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        // The scene reader refuses these already; a scene built in code meets the same rule (the
        // tracer ignores the bottom row, the raster divides by it).
        const glm::mat4& m = object.model;
        if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
            throw fileError(scene.source, "objects[" + std::to_string(i) + "]: the model matrix is not affine (its bottom row is " +
                                              number(m[0][3]) + " " + number(m[1][3]) + " " + number(m[2][3]) + " " + number(m[3][3]) +
                                              ", celray draws only 0 0 0 1)");
        // Checked apart from the extent: that takes fmax over corners, which passes a NaN over.
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 3; ++row)
                if (!std::isfinite(m[column][row]))
                    throw fileError(scene.source, "objects[" + std::to_string(i) + "]: the model matrix holds " + number(m[column][row]) +
                                                      " (column " + std::to_string(column) + ", row " + std::to_string(row) +
                                                      "); celray draws only finite transforms");
        if (!object.mesh || object.mesh->positions.empty()) continue;
        auto [it, fresh] = bounds.try_emplace(object.mesh.get());
        if (fresh) it->second = meshBounds(*object.mesh);
        const float extent = worldExtent(object, it->second);
        if (!(extent <= kMaxGeometryCoordinate)) {
            const std::string which = object.mesh->source == scene.source ? std::string("the mesh")
                                                                          : "objects[" + std::to_string(i) + "] (" + object.mesh->source + ")";
            throw fileError(scene.source, which + " reaches coordinate " + number(extent) + (object.mesh->source == scene.source ? "" : " after its transform") +
                                              "; celray traces geometry within +-" + number(kMaxGeometryCoordinate));
        }
    }
}

namespace {

// The camera's reach: what validateExtent checked besides the geometry (a light's: validateLight).
void validateViewExtent(const Scene& scene) {
    const float eye = largestCoordinate(scene.camera.eye);
    if (!(eye <= kMaxViewCoordinate))
        throw fileError(scene.source, "camera: the eye is at coordinate " + number(eye) + "; celray traces from within +-" +
                                          number(kMaxViewCoordinate) + (scene.objects.size() == 1 && scene.objects[0].mesh &&
                                                                                scene.objects[0].mesh->source == scene.source
                                                                            ? " (framing this mesh puts the camera that far out)"
                                                                            : ""));
}
// Every slot a mesh uses needs an entry in its object's "materials" (an empty list: one material for all).
void validateMaterialSlots(const Scene& scene) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        if (!object.mesh || object.materials.empty()) continue;
        const std::vector<std::uint32_t>& slots = object.mesh->materialSlots;
        const auto highest = std::max_element(slots.begin(), slots.end());
        if (highest == slots.end() || *highest < object.materials.size()) continue;
        const std::size_t triangle = std::size_t(highest - slots.begin());
        throw fileError(scene.source, "objects[" + std::to_string(i) + "] (" + object.mesh->source + "): triangle " + std::to_string(triangle) +
                                          " uses material slot " + std::to_string(*highest) + ", but \"materials\" has " +
                                          std::to_string(object.materials.size()) + (object.materials.size() == 1 ? " entry" : " entries") +
                                          " (slots 0 to " + std::to_string(object.materials.size() - 1) + ")");
    }
}
}  // namespace

std::size_t framebufferBytes(int width, int height) {
    return std::size_t(width) * std::size_t(height) * kBytesPerPixel;
}

static_assert(kMaxImageSide == 32768 && kMaxSamples == 16, "kImageFields (celray/scene.hpp) declares these ranges");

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
    const MemoryLimit have = availableMemory();
    if (need > have.bytes / 2)
        fail(std::to_string(image.width) + "x" + std::to_string(image.height) + " needs " + humanBytes(double(need)) +
             " of framebuffer, more than half of " + have.what + ", " + humanBytes(double(have.bytes)));
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(image.background[c])) fail("background must be finite");
    if (!image.filter.isPixelBox()) {
        const std::string bad = checkFilterWidth(image.filter.width);
        if (!bad.empty()) fail("filter: " + bad);
        // A wider filter keeps every sample (and its rows once filtered) until the image is resolved.
        const double s = double(image.samples), pixels = double(image.width) * double(image.height);
        const double samples = pixels * s * s * 16.0 + pixels * s * 16.0;
        if (samples + double(need) > double(have.bytes / 2))
            fail("the " + std::string(filterTypeName(image.filter.type)) + " filter at " + std::to_string(image.width) + "x" +
                 std::to_string(image.height) + " with " + std::to_string(image.samples) + "x" + std::to_string(image.samples) +
                 " samples needs " + humanBytes(samples) + " of samples, more than half of " + have.what);
    }
}

// The same limits the scene reader applies (scene_lines.cpp), for scenes built in code.
void validateLineStyle(const LineStyle& style, const std::string& source, const std::string& where) {
    // The ranges are the table's (celray/lines.hpp), in its order.
    for (const Field<LineStyle>& f : kLineFields) {
        checkField(f, style, source, where);
        if (std::string(f.key) == "kinds" && (style.kinds & ~kLineAllKinds)) throw fileError(source, where + ".kinds: holds an unknown kind bit");
    }
}

void validateSettings(const Scene& scene) {
    validateImageSettings(scene.image, scene.source);
    validateCamera(scene.camera, scene.source);
    if (!finiteMatrices(scene.camera, scene.image.width, scene.image.height))
        throw fileError(scene.source, "camera: the projection overflows float at this image's aspect ratio");
    validateViewExtent(scene);
    validateLights(scene.lights, scene.source);
    const glm::vec4 light = scene.keyLight().seedPosition();
    // In double and relative to the points' own size: a scene a millionth of a unit across (and its
    // light, placed beside its eye) is as valid as one a billion units across. A direction has no
    // position, so the eye's distance from the origin says nothing about it.
    const glm::dvec3 eye(scene.camera.eye), lightPoint(light);
    const double separation = light.w != 0.0f ? glm::length(lightPoint - eye) : glm::length(lightPoint);
    const double size = light.w != 0.0f ? std::fmax(glm::length(eye), glm::length(lightPoint)) : 0.0;
    const bool directionMatters = scene.toon.lighting == LightingMode::Seed || light.w == 0.0f;
    if (directionMatters && !(separation > 1e-6 * size))
        throw fileError(scene.source, light.w != 0.0f
                                          ? "lights[0].position: is at the camera eye, which leaves the key light's direction undefined"
                                          : "lights[0].direction: must not be the zero vector");
    const ToonPreset& toon = scene.toon;
    if (!(toon.silhouetteThreshold >= 0.0f && toon.silhouetteThreshold < 1.0f))
        throw fileError(scene.source, "toon: silhouetteThreshold must be in [0, 1)");
    if (!(toon.bandThreshold >= 0.0f && toon.bandThreshold < toon.highlightThreshold && toon.highlightThreshold <= 1.0f))
        throw fileError(scene.source, "toon: need 0 <= bandThreshold < highlightThreshold <= 1");
    if (!std::isfinite(toon.midScale) || !std::isfinite(toon.lowScale))
        throw fileError(scene.source, "toon: midScale and lowScale must be finite");
    if (toon.model) validateToonModel(*toon.model, scene.source, "toon");
    // A ramp is loaded data (celray/toon_ramp.hpp): a render reads its texels, never its file.
    if (toon.model && !toon.model->rampPath.empty() && toon.model->ramp.empty())
        throw fileError(scene.source, "toon.ramp: the ramp's texels are not read (set a ramp file with setToonRamp, celray/toon_ramp.hpp)");
    validateLineStyle(scene.lines, scene.source, "lines");
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const std::string where = "objects[" + std::to_string(i) + "]";
        if (object.lines) validateLineStyle(*object.lines, scene.source, where + ".lines");
        if (object.toon) validateToonOverride(scene, *object.toon, where);
        auto material = [&](const Material& m, const std::string& path) {
            if (m.lines) validateLineStyle(*m.lines, scene.source, path + ".lines");
            if (m.toon) validateToonOverride(scene, *m.toon, path);
        };
        if (object.materials.empty()) material(object.material, where + ".material");
        for (std::size_t k = 0; k < object.materials.size(); ++k) material(object.materials[k], where + ".materials[" + std::to_string(k) + "]");
    }
}

void validateScene(const Scene& scene) {
    // The geometry first: a mesh beyond the traceable range is the cause, a camera framed that far
    // out (validateSettings) only its consequence.
    validateGeometry(scene);
    validateSettings(scene);
    if (scene.objects.empty()) throw fileError(scene.source, "the scene has no objects");
    validateMaterialSlots(scene);
}

}  // namespace celray
