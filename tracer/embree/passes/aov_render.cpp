// The render passes: one render with the tile kernel keeping each sample's hit and the centre
// sample's shading values (aov_samples.hpp), then the channels made from them. The colour image is
// the same render's, so no pass can disagree with it.
#include <celray/aovs.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/aov_passes.hpp>
#include <celray/image_output.hpp>
#include <celray/lines.hpp>
#include "toon/base/fresh_memory.hpp"
#include "toon/image/cryptomatte.hpp"
#include "toon/scene/scene_names.hpp"
#include "tracer/embree/bvh/render_memory.hpp"
#include "tracer/embree/renderer.hpp"
#include "tracer/embree/worker_count.hpp"

namespace celray {

void AovSamples::allocate(int w, int h, int s, bool withPrimitives) {
    width = w;
    height = h;
    samples = s;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    if (withPrimitives)
        allocatePlanes({&object, &primitive}, pixels * samplesPerPixel(), kNoHit);
    else
        allocatePlane(object, pixels * samplesPerPixel(), kNoHit);
    allocatePlanes({&depth, &normalX, &normalY, &normalZ, &intensity}, pixels);
    allocatePlanes({&band, &shadowed}, pixels);
}

namespace {

static_assert(kNoHit == kNoCryptomatteName, "the object plane is read as Cryptomatte keys: background is background");

bool wanted(const Scene& scene, const char* pass) {
    return scene.image.aovs.empty() || std::find(scene.image.aovs.begin(), scene.image.aovs.end(), pass) != scene.image.aovs.end();
}

// The line kinds some drawn style asks for, in bit order.
std::vector<LineKind> drawnLineKinds(const Scene& scene) {
    std::uint8_t kinds = 0;
    for (const SceneObject& object : scene.objects)
        for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot) {
            const LineStyle& style = scene.lineStyleOf(object, slot);
            if (style.enabled) kinds |= style.kinds;
        }
    std::vector<LineKind> out;
    for (int bit = 1; bit <= kLineAllKinds; bit <<= 1)
        if (kinds & bit) out.push_back(LineKind(bit));
    return out;
}

// Runs body(first, end) over every row's pixels [first, end), rows in parallel (each pixel writes
// only its own values, so the split does not change a byte).
template <class Body>
void forEachRow(int width, int height, const Body& body) {
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 8), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y) body(std::size_t(y) * std::size_t(width), std::size_t(y + 1) * std::size_t(width));
    });
}

// Distinct names of `all` and, per entry, its index among them (equal names: one Cryptomatte id).
std::vector<std::string> distinct(const std::vector<std::string>& all, std::vector<std::uint32_t>& indexOf) {
    std::vector<std::string> names;
    std::map<std::string, std::uint32_t> seen;
    indexOf.clear();
    for (const std::string& name : all) {
        const auto [it, added] = seen.emplace(name, std::uint32_t(names.size()));
        if (added) names.push_back(name);
        indexOf.push_back(it->second);
    }
    return names;
}

// Each sample's material for the Cryptomatte ranking: through a table of the objects' materials
// where no object has material slots (no plane at all), else a plane of one index per sample.
struct SampleMaterials {
    std::vector<std::uint32_t> ofObject;  // without slots: the material of each object
    std::vector<std::uint32_t> ofSample;  // with slots: the material of each sample

    SampleMaterials(const Scene& scene, const MaterialNames& materials, const AovSamples& samples, bool needed) {
        if (!needed) return;
        if (samples.primitive.empty()) {  // no object has material slots (renderWithAovs)
            for (std::size_t i = 0; i < scene.objects.size(); ++i) ofObject.push_back(materials.of(scene, i, 0));
            return;
        }
        const std::size_t perPixel = samples.samplesPerPixel();
        allocatePlane(ofSample, samples.object.size(), kNoCryptomatteName);
        forEachRow(samples.width, samples.height, [&](std::size_t first, std::size_t end) {
            for (std::size_t k = first * perPixel; k < end * perPixel; ++k)
                if (samples.object[k] != kNoHit) ofSample[k] = materials.of(scene, samples.object[k], samples.primitive[k]);
        });
    }
    CryptomatteSamples cryptomatte(const AovSamples& samples) const {
        CryptomatteSamples out{samples.width, samples.height, samples.samples, samples.object.data(), ofObject.data()};
        if (!ofSample.empty()) out.keys = ofSample.data(), out.nameOfKey = nullptr;
        return out;
    }
    std::uint32_t of(const AovSamples& samples, std::size_t sample) const {
        const std::uint32_t object = samples.object[sample];
        if (!ofSample.empty()) return ofSample[sample];
        return object == kNoHit ? kNoCryptomatteName : ofObject[object];
    }
};

// The passes' planes filled in one parallel sweep over the pixels (null: not written).
struct PixelPlanes {
    float *r = nullptr, *g = nullptr, *b = nullptr, *a = nullptr;
    float *band = nullptr, *shadow = nullptr, *objectId = nullptr, *materialId = nullptr;
    const float* line = nullptr;
    std::vector<std::pair<LineKind, float*>> lineKinds;
};

}  // namespace

AovRender renderWithAovs(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats) {
    const int width = scene.image.width, height = scene.image.height;
    checkRenderMemory(scene, traced, true);
    tbb::task_arena arena(arenaConcurrency(options.threads));  // the render's thread count, for every pass
    const bool materialPasses = wanted(scene, "materialId") || wanted(scene, "CryptoMaterial");
    const bool slots = std::any_of(scene.objects.begin(), scene.objects.end(), [](const SceneObject& o) { return o.hasMaterialSlots(); });
    AovSamples samples;
    arena.execute([&] { samples.allocate(width, height, scene.image.samples, materialPasses && slots); });
    const auto mirrorOrGlass = [](const SceneObject& o) {
        return o.material.traced() || std::any_of(o.materials.begin(), o.materials.end(), [](const Material& m) { return m.traced(); });
    };
    if (wanted(scene, "reflection") && std::any_of(scene.objects.begin(), scene.objects.end(), mirrorOrGlass))
        arena.execute([&] { allocatePlane(samples.reflection, std::size_t(width) * std::size_t(height), 0.0f); });
    FramebufferOptions framebufferOptions;
    framebufferOptions.aovs = &samples;
    Framebuffer framebuffer = renderFramebuffer(scene, traced, options, framebufferOptions, stats);
    const std::size_t perPixel = samples.samplesPerPixel();
    const std::size_t centre = std::size_t(samples.samples / 2) * std::size_t(samples.samples) + std::size_t(samples.samples / 2);
    const bool pixelBox = scene.image.filter.isPixelBox();
    const MaterialNames materials = materialNames(scene);

    AovRender out;
    ChannelImage& passes = out.passes;
    passes.width = width;
    passes.height = height;
    // Every plane is listed first, in the documented order: the planes of the tile kernel's values
    // moved in, the others allocated side by side (their fresh pages are most of their cost), then
    // filled in one sweep. Half in the file where 11 significant bits hold the value (the passes'
    // doc says which and why): unit normals, [0, 1] fractions and the small integers of band and
    // shadow; 32-bit float for the colour (as -o writes it), depth and the ids.
    struct Listed {
        std::string name;
        std::vector<float> plane;
        ChannelFormat format;
    };
    std::vector<Listed> listed;
    std::vector<std::vector<float>*> fresh;
    constexpr ChannelFormat kFloat = ChannelFormat::Float, kHalf = ChannelFormat::Half;
    const auto add = [&](const std::string& name, ChannelFormat format) { listed.push_back({name, std::vector<float>(), format}); };
    const auto addMoved = [&](const std::string& name, std::vector<float>& plane, ChannelFormat format) {
        listed.push_back({name, std::move(plane), format});
    };
    for (const char* name : {"R", "G", "B"}) add(name, kFloat);
    add("A", kHalf);
    if (wanted(scene, "Z")) addMoved("Z", samples.depth, kFloat);
    if (wanted(scene, "N")) {
        addMoved("N.X", samples.normalX, kHalf);
        addMoved("N.Y", samples.normalY, kHalf);
        addMoved("N.Z", samples.normalZ, kHalf);
    }
    if (wanted(scene, "intensity")) addMoved("intensity", samples.intensity, kHalf);
    if (wanted(scene, "band")) add("band", kHalf);
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    const bool linesDrawn = framebuffer.lineStrength.size() == pixels;
    const std::vector<LineKind> lineKinds = linesDrawn ? drawnLineKinds(scene) : std::vector<LineKind>();
    if (wanted(scene, "line")) {
        if (linesDrawn)
            addMoved("line", framebuffer.lineStrength, kHalf);
        else
            add("line", kHalf);
        // The per-kind channels whenever a style draws lines (zero where none was drawn).
        for (const LineKind kind : drawnLineKinds(scene)) add(std::string("line.") + lineKindName(kind), kHalf);
    }
    if (wanted(scene, "shadow")) add("shadow", kHalf);
    if (wanted(scene, "objectId")) add("objectId", kFloat);
    if (wanted(scene, "materialId")) add("materialId", kFloat);
    if (!samples.reflection.empty()) addMoved("reflection", samples.reflection, kHalf);  // a share in [0, 1], as intensity
    for (Listed& entry : listed)
        if (entry.plane.size() != pixels) fresh.push_back(&entry.plane);
    arena.execute([&] { allocatePlanes(fresh, pixels); });
    for (Listed& entry : listed) passes.add(entry.name, std::move(entry.plane), entry.format);
    const auto planeOf = [&](const std::string& name) -> float* {
        for (std::size_t c = 0; c < passes.names.size(); ++c)
            if (passes.names[c] == name) return passes.planes[c].data();
        return nullptr;
    };
    PixelPlanes planes;
    planes.r = planeOf("R"), planes.g = planeOf("G"), planes.b = planeOf("B"), planes.a = planeOf("A");
    planes.band = planeOf("band"), planes.shadow = planeOf("shadow");
    planes.objectId = planeOf("objectId"), planes.materialId = planeOf("materialId");
    planes.line = linesDrawn ? planeOf("line") : nullptr;
    if (planes.line)
        for (const LineKind kind : lineKinds) planes.lineKinds.emplace_back(kind, planeOf(std::string("line.") + lineKindName(kind)));

    arena.execute([&] {
        const SampleMaterials sampleMaterials(scene, materials, samples, materialPasses);
        const float weight = 1.0f / float(perPixel);
        forEachRow(width, height, [&](std::size_t first, std::size_t end) {
            for (std::size_t p = first; p < end; ++p) {
                const glm::vec4& c = framebuffer.color[p];
                planes.r[p] = c.r, planes.g[p] = c.g, planes.b[p] = c.b;
                if (pixelBox) {
                    int covered = 0;
                    for (std::size_t k = p * perPixel; k < (p + 1) * perPixel; ++k) covered += samples.object[k] != kNoHit;
                    planes.a[p] = float(covered) * weight;
                } else {
                    planes.a[p] = c.a;  // the filtered coverage, as the colour image has it
                }
                if (planes.band) planes.band[p] = float(samples.band[p]);
                if (planes.shadow) planes.shadow[p] = float(samples.shadowed[p]);
                const std::size_t centreSample = p * perPixel + centre;
                if (planes.objectId) {
                    const std::uint32_t object = samples.object[centreSample];
                    planes.objectId[p] = object == kNoHit ? -1.0f : float(object);
                }
                if (planes.materialId) {
                    const std::uint32_t material = sampleMaterials.of(samples, centreSample);
                    planes.materialId[p] = material == kNoCryptomatteName ? -1.0f : float(material);
                }
                for (const auto& [kind, plane] : planes.lineKinds)
                    if (framebuffer.lineKind[p] == kind) plane[p] = planes.line[p];
            }
        });
        // The same reconstruction filter as the colour image, so a matte's edge is the alpha's.
        const FilterTaps taps = pixelBox ? FilterTaps() : filterTaps(scene.image.filter, samples.samples);
        const FilterTaps* filter = pixelBox ? nullptr : &taps;
        if (wanted(scene, "CryptoObject")) {
            std::vector<std::string> all;
            for (std::size_t i = 0; i < scene.objects.size(); ++i) all.push_back(objectName(scene, i));
            std::vector<std::uint32_t> indexOf;
            const std::vector<std::string> names = distinct(all, indexOf);
            const CryptomatteSamples objects{width, height, samples.samples, samples.object.data(), indexOf.data()};
            addCryptomatte(passes, "CryptoObject", names, objects, filter);
        }
        if (wanted(scene, "CryptoMaterial"))
            addCryptomatte(passes, "CryptoMaterial", materials.names, sampleMaterials.cryptomatte(samples), filter);
    });
    out.color = framebuffer.takeImage();
    return out;
}

}  // namespace celray
