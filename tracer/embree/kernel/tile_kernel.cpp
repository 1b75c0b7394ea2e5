#include "tracer/embree/kernel/tile_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "toon/image/half_rows.hpp"
#include "toon/shading/toon_shading.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"
#include "tracer/embree/kernel/toon_looks.hpp"
#include "tracer/embree/kernel/shade_hits.hpp"
#include "tracer/embree/kernel/transparency.hpp"
#include "tracer/embree/lines/oct_normal.hpp"

namespace celray {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int N = kPacketSize;

// The window-space depth OpenGL would give the hit point: clip = projection * view * p, NDC z =
// clip.z / clip.w, mapped to [0, 1] as glDepthRange(0, 1) does.
float windowDepth(const ShadingContext& c, const RTCRay16& ray, int lane) {
    const double t = ray.tfar[lane];
    const glm::dvec4 p(ray.org_x[lane] + t * ray.dir_x[lane], ray.org_y[lane] + t * ray.dir_y[lane],
                       ray.org_z[lane] + t * ray.dir_z[lane], 1.0);
    const glm::dvec4 clip = c.depthProjection * p;
    return float(0.5 * (clip.z / clip.w) + 0.5);
}

void writeRecords(const ShadingContext& c, const PacketSurface& s, const PacketColor& color, const int* valid,
                  const int* hit, const int* shadowed, const int* textured, const int* occluded, const float* reflected, const RTCRayHit16& rh,
                  const unsigned* objects, const std::uint32_t* looks, int bx, int by, Framebuffer& fb) {
    const RTCHit16& h = rh.hit;
    for (int lane = 0; lane < N; ++lane) {
        if (!valid[lane]) continue;
        PixelRecord& record = fb.records[fb.index(bx + (lane & 3), by + (lane >> 2))];
        if (!hit[lane]) {
            record = PixelRecord{};
            continue;
        }
        record.object = objects[lane];
        record.primitive = h.primID[lane];
        record.intensity = color.intensity[lane];
        record.facing = s.facing[lane];
        record.band = bandOf(color.intensity[lane], laneToon(c, looks, lane));
        record.silhouette = s.silhouette[lane] != 0;
        record.shadowed = shadowed[lane] != 0;
        record.occluded = occluded[lane] != 0;
        record.reflected = reflected[lane] > 0.0f;
        record.textured = textured[lane] != 0;
        record.intensityUnshadowed = s.intensity[lane];
        record.depth = windowDepth(c, rh.ray, lane);
    }
}

// object: hitObject() of each lane (an instance's object, not its mesh's geometry). The normal is
// Embree's geometric one, in world space once resolvePacketHits has run.
void writeLineHits(const int* valid, const int* hit, const RTCRayHit16& rh, const unsigned* object, int bx, int by, Framebuffer& fb) {
    for (int lane = 0; lane < N; ++lane) {
        if (!valid[lane]) continue;
        LineHit& out = fb.lineHits[fb.index(bx + (lane & 3), by + (lane >> 2))];
        if (!hit[lane]) {
            out = kNoLineHit;
            continue;
        }
        out.object = object[lane];
        out.primitive = rh.hit.primID[lane];
        out.t = rh.ray.tfar[lane];
        out.normal = encodeOctNormal(glm::vec3(rh.hit.Ng_x[lane], rh.hit.Ng_y[lane], rh.hit.Ng_z[lane]));
    }
}

// The passes' samples of one packet (aov_samples.hpp). Lanes without a hit read nothing of the
// surface or colour, which may hold another packet's values.
void writeAovSamples(const ShadingContext& c, const std::uint32_t* looks, const PacketSurface& s, const PacketColor& color, const int* valid,
                     const int* hit, const int* shadowed, const float* reflected, const RTCRayHit16& rh, const unsigned* objects, int bx,
                     int by, int sx, int sy, AovSamples& aov) {
    const std::size_t perPixel = aov.samplesPerPixel();
    const std::size_t sample = std::size_t(sy) * std::size_t(aov.samples) + std::size_t(sx);
    const bool centre = sx == aov.samples / 2 && sy == aov.samples / 2;
    // AovRecords::AsFile: the packet's normals and intensity as the file's halves, all lanes at once
    // (those without a hit convert whatever they hold and are not read).
    alignas(32) std::uint16_t halfX[N], halfY[N], halfZ[N], halfIntensity[N];
    const bool half = centre && aov.halfRecords;
    if (half)
        halfRow(s.normalX, N, halfX), halfRow(s.normalY, N, halfY), halfRow(s.normalZ, N, halfZ), halfRow(color.intensity, N, halfIntensity);
    for (int lane = 0; lane < N; ++lane) {
        if (!valid[lane]) continue;
        const std::size_t pixel = std::size_t(by + (lane >> 2)) * std::size_t(aov.width) + std::size_t(bx + (lane & 3));
        aov.object[pixel * perPixel + sample] = hit[lane] ? objects[lane] : kNoHit;
        if (!aov.primitive.empty()) aov.primitive[pixel * perPixel + sample] = hit[lane] ? rh.hit.primID[lane] : kNoHit;
        if (!centre) continue;
        if (!aov.reflection.empty()) aov.reflection[pixel] = hit[lane] ? reflected[lane] : 0.0f;
        if (!hit[lane]) {
            aov.depth[pixel] = kInf;
            if (half)
                aov.normalXHalf[pixel] = aov.normalYHalf[pixel] = aov.normalZHalf[pixel] = aov.intensityHalf[pixel] = 0;  // halfBits(0.0f)
            else
                aov.normalX[pixel] = aov.normalY[pixel] = aov.normalZ[pixel] = aov.intensity[pixel] = 0.0f;
            aov.band[pixel] = aov.shadowed[pixel] = 0;
            continue;
        }
        aov.depth[pixel] = -s.viewZ[lane];  // the camera looks down -Z in view space
        if (half) {
            aov.normalXHalf[pixel] = halfX[lane], aov.normalYHalf[pixel] = halfY[lane], aov.normalZHalf[pixel] = halfZ[lane];
            aov.intensityHalf[pixel] = halfIntensity[lane];
        } else {
            aov.normalX[pixel] = s.normalX[lane], aov.normalY[pixel] = s.normalY[lane], aov.normalZ[pixel] = s.normalZ[lane];
            aov.intensity[pixel] = color.intensity[lane];
        }
        aov.band[pixel] = std::uint8_t(bandOf(color.intensity[lane], laneToon(c, looks, lane)));
        aov.shadowed[pixel] = shadowed[lane] != 0;
    }
}

// A packet that saw only background: its pixels' records say "no hit" (nothing of the scratch
// storage, which still holds another packet's surface, is read).
void clearRecords(const int* valid, int bx, int by, Framebuffer& fb) {
    for (int lane = 0; lane < N; ++lane)
        if (valid[lane]) fb.records[fb.index(bx + (lane & 3), by + (lane >> 2))] = PixelRecord{};
}

// One pass's samples of a 4x4 block into the sample buffer (lanes outside the image skipped).
void storeSamples(const PacketPixels& sample, int bx, int by, int sx, int sy, int width, int height, SampleBuffer& buffer) {
    const int s = buffer.samples;
    for (int lane = 0; lane < N; ++lane) {
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        if (x < 0 || x >= width || y >= height) continue;
        buffer.at(x * s + sx, y * s + sy) = glm::vec4(sample.r[lane], sample.g[lane], sample.b[lane], sample.a[lane]);
    }
}

}  // namespace

RTCIntersectContext coherentContext() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return context;
}

int tileOrigin(const Framebuffer& framebuffer) {
    // Pixel x lies at data + 16 * (y * width + x); with a width divisible by four every row has the
    // same alignment, and blocks starting at a pixel whose address is a multiple of 64 write whole
    // cache lines.
    if (framebuffer.width % 4 != 0 || framebuffer.color.empty()) return 0;
    const auto address = reinterpret_cast<std::uintptr_t>(framebuffer.color.data());
    if (address % sizeof(glm::vec4) != 0) return 0;
    const int aligned = int(((64 - address % 64) % 64) / sizeof(glm::vec4));  // first aligned pixel, 0 to 3
    return aligned == 0 ? 0 : aligned - 4;
}

ShadingContext makeShadingContext(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera,
                                  bool shadows, bool clampSamples, bool keepRecords) {
    ShadingContext c{traced.scene, PrimaryRayGrid(camera, scene.image.width, scene.image.height, scene.image.samples)};
    const glm::mat4 view = camera.view();
    c.constants.view = view;
    c.constants.lightView = view * scene.keyLight().seedPosition();
    c.constants.parallelView = camera.projection()[3][3] != 0.0f;  // Camera::parallel: a projection that keeps w = 1
    c.constants.toon = scene.toon;
    c.constants.lightColor = scene.keyLight().color;
    c.constants.key = lightInView(scene.keyLight(), view);
    c.constants.toon.silhouetteThreshold = silhouetteCutoff(scene.toon);  // the lane kernels read only the cutoff
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        ShadingObject data;
        // The seed's vertex shader: fragNormal = mat3(transpose(inverse(vm))) * vertexNormal.
        data.normalMatrix = glm::mat3(glm::transpose(glm::inverse(view * object.model)));
        data.normals = object.mesh->normals.data();
        data.triangles = object.mesh->triangles.data();
        data.vertexCount = object.mesh->normals.size();
        data.material = object.material;
        if (object.hasMaterialSlots()) {
            data.slots = object.mesh->materialSlots.data();
            data.slotMaterials = object.materials;
        } else {
            data.material = object.materialFor(0);
        }
        c.objects.push_back(std::move(data));
    }
    addToonLooks(scene, c);
    ShadowSetup& shadow = c.shadowSetup;
    shadow.viewToWorld = glm::inverse(glm::mat3(view));  // a user's view matrix need not be rigid
    shadow.lightWorld = glm::vec3(scene.keyLight().seedPosition());
    shadow.towardsPoint = scene.toon.lighting == LightingMode::Point && c.constants.lightView.w != 0.0f;
    // In seed mode, or for a directional light, every point sees the light in the same direction.
    const glm::vec3 toLightView = lightDirectionView(c.constants.lightView, glm::vec3(0.0f), scene.toon.lighting);
    shadow.fixedDirection = glm::normalize(shadow.viewToWorld * toLightView);
    // About 170 float ulps of the largest coordinate: above the rounding of any hit point.
    shadow.epsilon = traced.scale * 2e-5f;
    // With alpha the background is transparent: what a sample that hit nothing adds is zero, and
    // the accumulated colour is premultiplied by the coverage.
    c.background = scene.image.alpha ? glm::vec3(0.0f) : scene.image.background;
    c.shadows = scene.keyLight().castsShadows(shadows);
    c.fills = makeFillLighting(scene, view, shadow.epsilon, shadows, traced.instances.any);
    c.occlusion = makeOcclusionSetup(scene, shadow.viewToWorld, shadow.epsilon, traced.instances.any);
    c.secondary = makeSecondarySetup(scene, view, shadow.epsilon);
    c.width = scene.image.width;
    c.height = scene.image.height;
    c.samples = scene.image.samples;
    c.clampSamples = clampSamples;
    c.keepRecords = keepRecords;
    c.keepIds = false;
    c.depthProjection = glm::dmat4(camera.projection()) * glm::dmat4(view);
    c.instances = &traced.instances;
    c.textures = TextureShading::make(scene, camera);
    c.transparent = anyTransparent(c.objects);
    return c;
}

constexpr int kMaxPackets = (kTileSize / 4) * (kTileSize / 4);

struct TileRenderer::Pass {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the tile, clipped
    int sx = 0, sy = 0;                  // the sub-pixel sample
    int packets = 0;                     // 4x4 blocks inside the image
    int bx[kMaxPackets], by[kMaxPackets];
    alignas(64) RTCRayHit16 rh[kMaxPackets];
    alignas(64) int valid[kMaxPackets][N];
    alignas(64) int hit[kMaxPackets][N];
    alignas(64) unsigned object[kMaxPackets][N];  // hitObject() of each lane
    bool anyHit[kMaxPackets];
    PacketTriangles triangles[kMaxPackets];
    PacketHits hits(int p) const {
        const RTCRayHit16& r = rh[p];
        return PacketHits{r.ray.org_x, r.ray.org_y, r.ray.org_z, r.ray.dir_x, r.ray.dir_y, r.ray.dir_z, r.ray.tfar,
                          r.hit.u,     r.hit.v,     object[p],    r.hit.primID, hit[p]};
    }
};

// The per-worker state beside the passes: the tile's accumulator and the shading scratch.
struct TileRenderer::Storage {
    static constexpr int kDepth = 3;
    Pass passes[kDepth];
    PacketPixels pixels[kMaxPackets];
    PacketSurface surface;
    PacketColor color;
    PacketPixels sample;  // one sample's values, for the sample buffer of a wide filter
    alignas(64) int shadowed[N];
    alignas(64) int textured[N];
    alignas(64) int occluded[N];
    alignas(64) std::uint32_t look[N];  // each lane's toon look (ShadingContext::looks), when there are several
    PacketColor lookColor;              // one further look's colours, merged lane by lane
    alignas(64) float reflected[N];  // the bounces' share of each lane's colour (secondary_rays.hpp)
};

namespace {
// One storage per worker thread, reused by every chunk of tiles and every frame that thread runs:
// no allocation (and on a virtual machine no fresh page faults) per TBB task.
struct ThreadStorage {
    std::unique_ptr<TileRenderer::Storage> storage;
    bool inUse = false;
};
thread_local ThreadStorage threadStorage;
}  // namespace

TileRenderer::TileRenderer(const ShadingContext& context, Framebuffer& framebuffer, TileCounters& counters)
    : c_(context), fb_(framebuffer), counters_(counters) {
    if (!threadStorage.inUse) {
        if (!threadStorage.storage) threadStorage.storage = std::make_unique<Storage>();
        threadStorage.inUse = true;
        storage_ = threadStorage.storage.get();
    } else {  // a second renderer on this thread (a nested render): storage of its own
        owned_ = std::make_unique<Storage>();
        storage_ = owned_.get();
    }
}

TileRenderer::~TileRenderer() {
    if (!owned_) threadStorage.inUse = false;
}

TileRenderer::Pass& TileRenderer::slot(long long index) { return storage_->passes[index % Storage::kDepth]; }

void TileRenderer::add(int x0, int y0) {
    const int s = c_.samples;
    for (int sy = 0; sy < s; ++sy) {
        for (int sx = 0; sx < s; ++sx) {
            Pass& pass = slot(traced_);
            pass.x0 = x0;
            pass.y0 = y0;
            pass.x1 = std::min(x0 + kTileSize, c_.width);
            pass.y1 = std::min(y0 + kTileSize, c_.height);
            pass.sx = sx;
            pass.sy = sy;
            trace(pass);
            ++traced_;
            while (fetched_ < traced_ - 1) fetch(slot(fetched_++));
            while (shaded_ < traced_ - 2) shade(slot(shaded_++));
        }
    }
}

void TileRenderer::finish() {
    while (fetched_ < traced_) fetch(slot(fetched_++));
    while (shaded_ < traced_) shade(slot(shaded_++));
    streamFence();
}

void TileRenderer::trace(Pass& pass) {
    const LaneKernels& kernels = laneKernels();
    pass.packets = 0;
    for (int y = pass.y0; y < pass.y1; y += 4)
        for (int x = pass.x0; x < pass.x1; x += 4, ++pass.packets) {
            pass.bx[pass.packets] = x;
            pass.by[pass.packets] = y;
        }
    RTCIntersectContext context = coherentContext();
    for (int p = 0; p < pass.packets; ++p) {
        counters_.primaryRays +=
            std::size_t(fillPrimaryPacket(kernels, c_.grid, pass.bx[p], pass.by[p], pass.sx, pass.sy, pass.rh[p], pass.valid[p]));
        rtcIntersect16(pass.valid[p], c_.scene, &context, &pass.rh[p]);
        pass.anyHit[p] = kernels.hitMask(pass.valid[p], pass.rh[p].hit.geomID, pass.hit[p]) != 0;
        if (pass.anyHit[p]) resolvePacketHits(*c_.instances, pass.valid[p], pass.rh[p].hit, pass.object[p]);
        if (pass.anyHit[p]) prefetchTriangles(c_.objects.data(), pass.hits(p));
    }
}

void TileRenderer::fetch(Pass& pass) {
    for (int p = 0; p < pass.packets; ++p)
        if (pass.anyHit[p]) fetchTriangles(c_.objects.data(), pass.hits(p), pass.triangles[p]);
}

void TileRenderer::shade(Pass& pass) {
    const LaneKernels& kernels = laneKernels();
    Storage& scratch = *storage_;
    const int s = c_.samples;
    const float weight = 1.0f / float(s * s);
    const glm::vec4 background(c_.background, 0.0f);
    const bool firstSample = pass.sx == 0 && pass.sy == 0;
    const bool lastSample = pass.sx == s - 1 && pass.sy == s - 1;
    const bool recordThis = c_.keepRecords && pass.sx == s / 2 && pass.sy == s / 2;
    const bool idsThis = c_.keepIds && pass.sx == s / 2 && pass.sy == s / 2;
    bool onlyBackground[kMaxPackets];
    for (int p = 0; p < pass.packets; ++p) {
        // With one sample a packet that hit nothing is the background colour throughout: written
        // directly below, with the accumulator's arithmetic done once.
        onlyBackground[p] = s == 1 && !pass.anyHit[p] && !c_.sampleBuffer;
        if (onlyBackground[p]) {
            if (recordThis) clearRecords(pass.valid[p], pass.bx[p], pass.by[p], fb_);
            if (idsThis) writeLineHits(pass.valid[p], pass.hit[p], pass.rh[p], pass.object[p], pass.bx[p], pass.by[p], fb_);
            if (c_.aovs)
                writeAovSamples(c_, scratch.look, scratch.surface, scratch.color, pass.valid[p], pass.hit[p], scratch.shadowed, scratch.reflected, pass.rh[p], pass.object[p],
                                pass.bx[p], pass.by[p], pass.sx, pass.sy, *c_.aovs);
            continue;
        }
        if (pass.anyHit[p])
            shadeHits(c_, pass.hits(p), pass.triangles[p], pass.rh[p], pass.bx[p], pass.by[p], pass.sx, pass.sy, scratch.surface,
                      scratch.color, scratch.shadowed, scratch.textured, scratch.occluded, scratch.reflected, scratch.look, scratch.lookColor, counters_);
        else
            {
            for (int* lanes : {scratch.shadowed, scratch.textured, scratch.occluded}) std::fill(lanes, lanes + N, 0);
            std::fill(scratch.reflected, scratch.reflected + N, 0.0f);
        }
        if (c_.transparent && pass.anyHit[p] &&
            anyLaneTransparent(c_.objects.data(), pass.object[p], pass.rh[p].hit.primID, pass.hit[p])) {
            // Layers behind semi-transparent hits (transparency.hpp), composited per sample.
            compositeLayers(c_, pass.rh[p], pass.hit[p], pass.object[p], scratch.color, c_.clampSamples, pass.bx[p], pass.by[p],
                            pass.sx, pass.sy, scratch.sample, counters_);
            accumulateComposite(scratch.sample, weight, firstSample, scratch.pixels[p]);
            if (c_.sampleBuffer) storeSamples(scratch.sample, pass.bx[p], pass.by[p], pass.sx, pass.sy, c_.width, c_.height, *c_.sampleBuffer);
        } else {
            kernels.accumulate(scratch.color, pass.hit[p], background, c_.clampSamples, weight, firstSample, scratch.pixels[p]);
            if (c_.sampleBuffer) {
                // The sample alone: what the accumulator adds with weight 1 to zero.
                kernels.accumulate(scratch.color, pass.hit[p], background, c_.clampSamples, 1.0f, true, scratch.sample);
                storeSamples(scratch.sample, pass.bx[p], pass.by[p], pass.sx, pass.sy, c_.width, c_.height, *c_.sampleBuffer);
            }
        }
        if (recordThis)
            writeRecords(c_, scratch.surface, scratch.color, pass.valid[p], pass.hit[p], scratch.shadowed, scratch.textured, scratch.occluded,
                         scratch.reflected, pass.rh[p], pass.object[p], scratch.look, pass.bx[p], pass.by[p], fb_);
        if (idsThis) writeLineHits(pass.valid[p], pass.hit[p], pass.rh[p], pass.object[p], pass.bx[p], pass.by[p], fb_);
        if (c_.aovs)
            writeAovSamples(c_, scratch.look, scratch.surface, scratch.color, pass.valid[p], pass.hit[p], scratch.shadowed, scratch.reflected, pass.rh[p], pass.object[p],
                            pass.bx[p], pass.by[p], pass.sx, pass.sy, *c_.aovs);
    }
    if (!lastSample) return;
    // What accumulate() makes of a background lane: vec4(0) + clamp(background) * weight.
    const glm::vec4 backgroundPixel = glm::vec4(0.0f) + (c_.clampSamples ? glm::clamp(background, 0.0f, 1.0f) : background) * weight;
    for (int p = 0; p < pass.packets; ++p) {
        // A block may start left of the image (tileOrigin() aligns blocks to cache lines).
        const int first = std::max(0, -pass.bx[p]);
        const int count = std::min(4, pass.x1 - pass.bx[p]) - first;
        const int rowCount = std::min(4, pass.y1 - pass.by[p]);
        glm::vec4* rows[4];
        for (int row = 0; row < rowCount; ++row) rows[row] = &fb_.color[fb_.index(pass.bx[p] + first, pass.by[p] + row)];
        if (onlyBackground[p])
            kernels.fillPixels(backgroundPixel, rows, first, count, rowCount);
        else
            kernels.storePixels(scratch.pixels[p], rows, first, count, rowCount);
    }
}

}  // namespace celray
