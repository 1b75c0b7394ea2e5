// The render passes: one render with the tile kernel keeping each sample's hit and the centre
// sample's shading values (aov_samples.hpp), then the channels made from them. The colour image is
// the same render's, so no pass can disagree with it.
#include <celray/aovs.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/aov_passes.hpp>
#include <celray/image_output.hpp>
#include <celray/lines.hpp>
#include "toon/base/fresh_memory.hpp"
#include "toon/image/cryptomatte.hpp"
#include "toon/image/exr_channel_writer.hpp"
#include "toon/image/half_rows.hpp"
#include "toon/scene/scene_names.hpp"
#include "tracer/embree/bvh/render_memory.hpp"
#include "tracer/embree/renderer.hpp"
#include "tracer/embree/worker_count.hpp"

namespace celray {

void AovSamples::allocate(int w, int h, int s, bool withPrimitives, bool half, bool whole) {
    width = w;
    height = h;
    samples = s;
    halfRecords = half;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    const auto record = [whole](auto& plane, std::size_t n, auto fill) {
        allocateUnfilledPlane(plane, n);
        if (!whole) std::fill(plane.begin(), plane.end(), fill);
    };
    record(object, pixels * samplesPerPixel(), kNoHit);
    if (withPrimitives) record(primitive, pixels * samplesPerPixel(), kNoHit);
    if (half) {
        allocatePlane(depth, pixels);
        for (RecordPlane<std::uint16_t>* plane : {&normalXHalf, &normalYHalf, &normalZHalf, &intensityHalf}) record(*plane, pixels, std::uint16_t(0));
    } else {
        allocatePlanes({&depth, &normalX, &normalY, &normalZ, &intensity}, pixels);
    }
    record(band, pixels, std::uint8_t(0));
    record(shadowed, pixels, std::uint8_t(0));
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

}  // namespace

// Where each channel's values come from: a plane the render recorded (moved out or read as it
// is), or made per pixel from the records when a row is written (no plane of its own until
// takePasses() asks for the planes).
// HalfPlane: a record held as the file's halves (AovRecords::AsFile), widened exactly.
enum class PassSource { Plane, HalfPlane, Red, Green, Blue, Alpha, Band, Shadow, LineOfKind, Zero, ObjectId, MaterialId };

struct AovPass {
    std::string name;
    ChannelFormat format = ChannelFormat::Float;
    PassSource source = PassSource::Zero;
    std::vector<float>* plane = nullptr;  // PassSource::Plane: the record, held by the frame
    const RecordPlane<std::uint16_t>* half = nullptr;  // PassSource::HalfPlane: the same as halves
    LineKind kind = LineKind(0);          // PassSource::LineOfKind
};

struct AovFrame::State {
    int width = 0, height = 0;
    int threads = 0;  // RenderOptions::threads: every pass runs in an arena of the render's size
    bool pixelBox = true;
    std::size_t perPixel = 1, centre = 0;
    AovSamples samples;
    Framebuffer framebuffer;
    std::optional<SampleMaterials> materials;
    std::vector<AovPass> passes;                  // in the documented order, then the Cryptomatte layers
    std::vector<CryptomatteRanks> cryptomatte;    // per type: its ranks, layers and header attributes

    // Writes row y of `pass` (width values) to `out`: each pixel's value from its own records
    // only, so no split into rows changes a byte. One loop per source (the choice made once a row).
    void fillRow(const AovPass& pass, int y, float* out) const {
        const std::size_t first = std::size_t(y) * std::size_t(width), n = std::size_t(width);
        const glm::vec4* color = framebuffer.color.data() + first;
        const auto each = [&](const auto& value) {
            for (std::size_t x = 0; x < n; ++x) out[x] = value(x, first + x);
        };
        switch (pass.source) {
        case PassSource::Plane: std::copy_n(pass.plane->data() + first, n, out); break;
        case PassSource::HalfPlane: floatRow(pass.half->data() + first, n, out); break;
        case PassSource::Red: each([&](std::size_t x, std::size_t) { return color[x].r; }); break;
        case PassSource::Green: each([&](std::size_t x, std::size_t) { return color[x].g; }); break;
        case PassSource::Blue: each([&](std::size_t x, std::size_t) { return color[x].b; }); break;
        case PassSource::Alpha:
            if (pixelBox) {
                const float weight = 1.0f / float(perPixel);
                each([&](std::size_t, std::size_t p) {
                    int covered = 0;
                    for (std::size_t k = p * perPixel; k < (p + 1) * perPixel; ++k) covered += samples.object[k] != kNoHit;
                    return float(covered) * weight;
                });
            } else {
                each([&](std::size_t x, std::size_t) { return color[x].a; });  // the filtered coverage, as the colour image has it
            }
            break;
        case PassSource::Band: each([&](std::size_t, std::size_t p) { return float(samples.band[p]); }); break;
        case PassSource::Shadow: each([&](std::size_t, std::size_t p) { return float(samples.shadowed[p]); }); break;
        case PassSource::LineOfKind:
            each([&](std::size_t, std::size_t p) { return framebuffer.lineKind[p] == pass.kind ? framebuffer.lineStrength[p] : 0.0f; });
            break;
        case PassSource::Zero: std::fill_n(out, n, 0.0f); break;
        case PassSource::ObjectId:
            each([&](std::size_t, std::size_t p) {
                const std::uint32_t object = samples.object[p * perPixel + centre];
                return object == kNoHit ? -1.0f : float(object);
            });
            break;
        case PassSource::MaterialId:
            each([&](std::size_t, std::size_t p) {
                const std::uint32_t material = materials->of(samples, p * perPixel + centre);
                return material == kNoCryptomatteName ? -1.0f : float(material);
            });
            break;
        }
    }
};

AovFrame::AovFrame() = default;
AovFrame::AovFrame(AovFrame&&) noexcept = default;
AovFrame& AovFrame::operator=(AovFrame&&) noexcept = default;
AovFrame::~AovFrame() = default;

const Image& AovFrame::color() const { return state_->framebuffer.image(); }

Image AovFrame::takeColor() { return state_->framebuffer.takeImage(); }

void AovFrame::writePasses(const std::string& path) const {
    const State& s = *state_;
    ChannelImageData data;
    data.width = s.width;
    data.height = s.height;
    std::vector<ChannelRows> rows;
    for (const AovPass& pass : s.passes) {
        data.names.push_back(pass.name);
        data.half.push_back(pass.format == ChannelFormat::Half);
        const bool recorded = pass.source == PassSource::Plane;
        data.planes.push_back(recorded ? pass.plane->data() : nullptr);
        rows.push_back(recorded ? ChannelRows() : ChannelRows([&s, &pass](int y, float* out) { s.fillRow(pass, y, out); }));
    }
    for (const CryptomatteRanks& ranks : s.cryptomatte) {
        for (std::size_t c = 0; c < ranks.channels(); ++c) {
            data.names.push_back(ranks.channelName(c));
            data.half.push_back(false);  // ids are float bit patterns (cryptomatte.hpp)
            // Rank 0 as its planes; the ranks past it from their rows (zero where none).
            data.planes.push_back(c == 0 ? ranks.id.data() : c == 1 ? ranks.coverage.data() : nullptr);
            rows.push_back(c < 2 ? ChannelRows() : ChannelRows([&ranks, c](int y, float* out) { ranks.row(c, y, out); }));
        }
        data.attributes.insert(data.attributes.end(), ranks.attributes.begin(), ranks.attributes.end());
    }
    tbb::task_arena arena(arenaConcurrency(s.threads));
    arena.execute([&] { writeChannelImageData(path, data, rows); });
}

ChannelImage AovFrame::takePasses() {
    State& s = *state_;
    ChannelImage passes;
    passes.width = s.width;
    passes.height = s.height;
    const std::size_t pixels = std::size_t(s.width) * std::size_t(s.height);
    for (const AovPass& pass : s.passes) {
        passes.names.push_back(pass.name);
        passes.planes.emplace_back();
        passes.formats.push_back(pass.format);
    }
    std::vector<std::vector<float>*> fresh;
    std::vector<std::size_t> made;
    for (std::size_t c = 0; c < s.passes.size(); ++c)
        if (s.passes[c].source != PassSource::Plane) fresh.push_back(&passes.planes[c]), made.push_back(c);
    tbb::task_arena arena(arenaConcurrency(s.threads));
    arena.execute([&] {
        allocatePlanes(fresh, pixels);  // side by side: their fresh pages are most of their cost
        tbb::parallel_for(tbb::blocked_range<int>(0, s.height, 8), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y != rows.end(); ++y)
                for (const std::size_t c : made) s.fillRow(s.passes[c], y, passes.planes[c].data() + std::size_t(y) * std::size_t(s.width));
        });
    });
    // The records last: a made channel (line.<kind>) may read one.
    for (std::size_t c = 0; c < s.passes.size(); ++c)
        if (s.passes[c].source == PassSource::Plane) passes.planes[c] = std::move(*s.passes[c].plane);
    arena.execute([&] {
        for (CryptomatteRanks& ranks : s.cryptomatte) addCryptomatte(passes, std::move(ranks));
    });
    s.passes.clear();
    s.cryptomatte.clear();
    return passes;
}

AovFrame renderAovFrame(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats,
                        AovRecords records) {
    const int width = scene.image.width, height = scene.image.height;
    checkRenderMemory(scene, traced, true);
    tbb::task_arena arena(arenaConcurrency(options.threads));  // the render's thread count, for every pass
    const bool materialPasses = wanted(scene, "materialId") || wanted(scene, "CryptoMaterial");
    const bool slots = std::any_of(scene.objects.begin(), scene.objects.end(), [](const SceneObject& o) { return o.hasMaterialSlots(); });
    AovFrame frame;
    frame.state_ = std::make_unique<AovFrame::State>();
    AovFrame::State& s = *frame.state_;
    s.width = width, s.height = height, s.threads = options.threads;
    AovSamples& samples = s.samples;
    arena.execute([&] { samples.allocate(width, height, scene.image.samples, materialPasses && slots, records == AovRecords::AsFile,
                                                options.window.empty()); });
    const auto mirrorOrGlass = [](const SceneObject& o) {
        return o.material.traced() || std::any_of(o.materials.begin(), o.materials.end(), [](const Material& m) { return m.traced(); });
    };
    if (wanted(scene, "reflection") && std::any_of(scene.objects.begin(), scene.objects.end(), mirrorOrGlass))
        arena.execute([&] { allocatePlane(samples.reflection, std::size_t(width) * std::size_t(height), 0.0f); });
    FramebufferOptions framebufferOptions;
    framebufferOptions.aovs = &samples;
    s.framebuffer = renderFramebuffer(scene, traced, options, framebufferOptions, stats);
    s.perPixel = samples.samplesPerPixel();
    s.centre = std::size_t(samples.samples / 2) * std::size_t(samples.samples) + std::size_t(samples.samples / 2);
    s.pixelBox = scene.image.filter.isPixelBox();
    const MaterialNames materials = materialNames(scene);

    // Every channel in the documented order. Half in the file where 11 significant bits hold the
    // value (the passes' doc says which and why): unit normals, [0, 1] fractions and the small
    // integers of band and shadow; 32-bit float for the colour (as -o writes it), depth and the ids.
    constexpr ChannelFormat kFloat = ChannelFormat::Float, kHalf = ChannelFormat::Half;
    const auto add = [&](const std::string& name, ChannelFormat format, PassSource source, LineKind kind = LineKind(0)) {
        s.passes.push_back({name, format, source, nullptr, nullptr, kind});
    };
    const auto addRecord = [&](const std::string& name, std::vector<float>& plane, ChannelFormat format) {
        s.passes.push_back({name, format, PassSource::Plane, &plane, nullptr, LineKind(0)});
    };
    const auto addHalfRecord = [&](const std::string& name, std::vector<float>& plane, const RecordPlane<std::uint16_t>& half) {
        if (samples.halfRecords)
            s.passes.push_back({name, kHalf, PassSource::HalfPlane, nullptr, &half, LineKind(0)});
        else
            addRecord(name, plane, kHalf);
    };
    add("R", kFloat, PassSource::Red), add("G", kFloat, PassSource::Green), add("B", kFloat, PassSource::Blue);
    add("A", kHalf, PassSource::Alpha);
    if (wanted(scene, "Z")) addRecord("Z", samples.depth, kFloat);
    if (wanted(scene, "N")) {
        addHalfRecord("N.X", samples.normalX, samples.normalXHalf);
        addHalfRecord("N.Y", samples.normalY, samples.normalYHalf);
        addHalfRecord("N.Z", samples.normalZ, samples.normalZHalf);
    }
    if (wanted(scene, "intensity")) addHalfRecord("intensity", samples.intensity, samples.intensityHalf);
    if (wanted(scene, "band")) add("band", kHalf, PassSource::Band);
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    const bool linesDrawn = s.framebuffer.lineStrength.size() == pixels;
    if (wanted(scene, "line")) {
        if (linesDrawn)
            addRecord("line", s.framebuffer.lineStrength, kHalf);
        else
            add("line", kHalf, PassSource::Zero);
        // The per-kind channels whenever a style draws lines (zero where none was drawn).
        for (const LineKind kind : drawnLineKinds(scene))
            add(std::string("line.") + lineKindName(kind), kHalf, linesDrawn ? PassSource::LineOfKind : PassSource::Zero, kind);
    }
    if (wanted(scene, "shadow")) add("shadow", kHalf, PassSource::Shadow);
    if (wanted(scene, "objectId")) add("objectId", kFloat, PassSource::ObjectId);
    if (wanted(scene, "materialId")) add("materialId", kFloat, PassSource::MaterialId);
    if (!samples.reflection.empty()) addRecord("reflection", samples.reflection, kHalf);  // a share in [0, 1], as intensity

    arena.execute([&] {
        s.materials.emplace(scene, materials, samples, materialPasses);
        // The same reconstruction filter as the colour image, so a matte's edge is the alpha's.
        const FilterTaps taps = s.pixelBox ? FilterTaps() : filterTaps(scene.image.filter, samples.samples);
        const FilterTaps* filter = s.pixelBox ? nullptr : &taps;
        if (wanted(scene, "CryptoObject")) {
            std::vector<std::string> all;
            for (std::size_t i = 0; i < scene.objects.size(); ++i) all.push_back(objectName(scene, i));
            std::vector<std::uint32_t> indexOf;
            const std::vector<std::string> names = distinct(all, indexOf);
            const CryptomatteSamples objects{width, height, samples.samples, samples.object.data(), indexOf.data()};
            s.cryptomatte.push_back(rankCryptomatte("CryptoObject", names, objects, filter));
        }
        if (wanted(scene, "CryptoMaterial"))
            s.cryptomatte.push_back(rankCryptomatte("CryptoMaterial", materials.names, s.materials->cryptomatte(samples), filter));
    });
    return frame;
}

AovRender renderWithAovs(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats) {
    AovFrame frame = renderAovFrame(scene, traced, options, stats);
    AovRender out;
    out.passes = frame.takePasses();
    out.color = frame.takeColor();
    return out;
}

}  // namespace celray
