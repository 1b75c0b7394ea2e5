// The render passes: one render with the tile kernel keeping each sample's hit and the centre
// sample's shading values (aov_samples.hpp), then the channels made from them. The colour image is
// the same render's, so no pass can disagree with it.
#include <celray/aovs.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/aov_passes.hpp>
#include <celray/lines.hpp>
#include "toon/image/cryptomatte.hpp"
#include "toon/scene/scene_names.hpp"
#include "tracer/embree/renderer.hpp"
#include "tracer/embree/worker_count.hpp"

namespace celray {

void AovSamples::allocate(int w, int h, int s) {
    width = w;
    height = h;
    samples = s;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    object.assign(pixels * samplesPerPixel(), kNoHit);
    primitive.assign(pixels * samplesPerPixel(), kNoHit);
    for (std::vector<float>* plane : {&depth, &normalX, &normalY, &normalZ, &intensity}) plane->assign(pixels, 0.0f);
    band.assign(pixels, 0);
    shadowed.assign(pixels, 0);
}

namespace {

bool wanted(const Scene& scene, const char* pass) {
    return scene.image.aovs.empty() || std::find(scene.image.aovs.begin(), scene.image.aovs.end(), pass) != scene.image.aovs.end();
}

// The line kinds some drawn style asks for, in bit order.
std::vector<LineKind> drawnLineKinds(const Scene& scene) {
    std::uint8_t kinds = 0;
    for (const SceneObject& object : scene.objects) {
        const LineStyle& style = object.lines ? *object.lines : scene.lines;
        if (style.enabled) kinds |= style.kinds;
    }
    std::vector<LineKind> out;
    for (int bit = 1; bit <= kLineAllKinds; bit <<= 1)
        if (kinds & bit) out.push_back(LineKind(bit));
    return out;
}

// Runs body(pixel) over every pixel in the render's arena (each pixel writes only its own values).
template <class Body>
void forEachPixel(const RenderOptions& options, std::size_t pixels, const Body& body) {
    tbb::task_arena arena(arenaConcurrency(options.threads));
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 1 << 14), [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t p = range.begin(); p != range.end(); ++p) body(p);
        });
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

}  // namespace

AovRender renderWithAovs(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats) {
    const int width = scene.image.width, height = scene.image.height;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    AovSamples samples;
    samples.allocate(width, height, scene.image.samples);
    FramebufferOptions framebufferOptions;
    framebufferOptions.aovs = &samples;
    Framebuffer framebuffer = renderFramebuffer(scene, traced, options, framebufferOptions, stats);
    const std::size_t perPixel = samples.samplesPerPixel();
    const MaterialNames materials = materialNames(scene);
    // Each sample's material, as an index into materials.names (kNoCryptomatteName: background).
    std::vector<std::uint32_t> sampleMaterial(samples.object.size(), kNoCryptomatteName);
    forEachPixel(options, pixels, [&](std::size_t p) {
        for (std::size_t k = p * perPixel; k < (p + 1) * perPixel; ++k)
            if (samples.object[k] != kNoHit) sampleMaterial[k] = materials.of(scene, samples.object[k], samples.primitive[k]);
    });

    AovRender out;
    ChannelImage& passes = out.passes;
    passes.width = width;
    passes.height = height;
    {
        const std::size_t first = passes.planes.size();
        for (const char* name : {"R", "G", "B", "A"}) passes.add(name);
        float* r = passes.planes[first].data();
        float* g = passes.planes[first + 1].data();
        float* b = passes.planes[first + 2].data();
        float* a = passes.planes[first + 3].data();
        const float weight = 1.0f / float(perPixel);
        forEachPixel(options, pixels, [&](std::size_t p) {
            const glm::vec4& c = framebuffer.color[p];
            r[p] = c.r, g[p] = c.g, b[p] = c.b;
            int covered = 0;
            for (std::size_t k = p * perPixel; k < (p + 1) * perPixel; ++k) covered += samples.object[k] != kNoHit;
            a[p] = float(covered) * weight;
        });
    }
    const std::size_t centre = std::size_t(samples.samples / 2) * std::size_t(samples.samples) + std::size_t(samples.samples / 2);
    if (wanted(scene, "Z")) passes.add("Z") = samples.depth;
    if (wanted(scene, "N")) {
        passes.add("N.X") = samples.normalX;
        passes.add("N.Y") = samples.normalY;
        passes.add("N.Z") = samples.normalZ;
    }
    if (wanted(scene, "intensity")) passes.add("intensity") = samples.intensity;
    if (wanted(scene, "band")) {
        std::vector<float>& band = passes.add("band");
        for (std::size_t p = 0; p < pixels; ++p) band[p] = float(samples.band[p]);
    }
    if (wanted(scene, "line")) {
        const bool drawn = framebuffer.lineStrength.size() == pixels;
        std::vector<float>& line = passes.add("line");
        if (drawn) line = framebuffer.lineStrength;
        for (const LineKind kind : drawnLineKinds(scene)) {
            std::vector<float>& plane = passes.add(std::string("line.") + lineKindName(kind));
            if (!drawn) continue;
            for (std::size_t p = 0; p < pixels; ++p)
                if (framebuffer.lineKind[p] == kind) plane[p] = framebuffer.lineStrength[p];
        }
    }
    if (wanted(scene, "shadow")) {
        std::vector<float>& shadow = passes.add("shadow");
        for (std::size_t p = 0; p < pixels; ++p) shadow[p] = float(samples.shadowed[p]);
    }
    if (wanted(scene, "objectId")) {
        std::vector<float>& id = passes.add("objectId");
        for (std::size_t p = 0; p < pixels; ++p) {
            const std::uint32_t object = samples.object[p * perPixel + centre];
            id[p] = object == kNoHit ? -1.0f : float(object);
        }
    }
    if (wanted(scene, "materialId")) {
        std::vector<float>& id = passes.add("materialId");
        for (std::size_t p = 0; p < pixels; ++p) {
            const std::uint32_t material = sampleMaterial[p * perPixel + centre];
            id[p] = material == kNoCryptomatteName ? -1.0f : float(material);
        }
    }
    const int perPixelCount = int(perPixel);
    if (wanted(scene, "CryptoObject")) {
        std::vector<std::string> all;
        for (std::size_t i = 0; i < scene.objects.size(); ++i) all.push_back(objectName(scene, i));
        std::vector<std::uint32_t> indexOf;
        const std::vector<std::string> names = distinct(all, indexOf);
        std::vector<std::uint32_t> sampleNames(samples.object.size(), kNoCryptomatteName);
        forEachPixel(options, pixels, [&](std::size_t p) {
            for (std::size_t k = p * perPixel; k < (p + 1) * perPixel; ++k)
                if (samples.object[k] != kNoHit) sampleNames[k] = indexOf[samples.object[k]];
        });
        addCryptomatte(passes, "CryptoObject", names, sampleNames, perPixelCount);
    }
    if (wanted(scene, "CryptoMaterial")) addCryptomatte(passes, "CryptoMaterial", materials.names, sampleMaterial, perPixelCount);
    out.color = std::move(static_cast<Image&>(framebuffer));
    return out;
}

}  // namespace celray
