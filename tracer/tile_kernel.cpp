#include "tracer/tile_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "toon/shading/toon_shading.hpp"
#include "tracer/lane_kernels.hpp"

namespace celray {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int N = kPacketSize;

RTCIntersectContext coherentContext() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return context;
}

// Occluded lanes come back with tfar = -inf.
void traceShadows(const ShadingContext& c, const PacketSurface& s, const int* hit, const RTCHit16& h, int* shadowed,
                  TileCounters& counters) {
    alignas(64) RTCRay16 ray;
    alignas(64) int need[N];
    const int active = laneKernels().shadowRays(c.shadowSetup, s, hit, h, ray, need);
    if (active == 0) return;
    RTCIntersectContext context = coherentContext();
    rtcOccluded16(need, c.scene, &context, &ray);
    counters.shadowRays += std::size_t(active);
    for (int i = 0; i < N; ++i) shadowed[i] = need[i] && ray.tfar[i] == -kInf;
}

void writeRecords(const ShadingContext& c, const PacketSurface& s, const PacketColor& color, const int* valid,
                  const int* hit, const int* shadowed, const RTCHit16& h, int bx, int by, Framebuffer& fb) {
    for (int lane = 0; lane < N; ++lane) {
        if (!valid[lane]) continue;
        PixelRecord& record = fb.records[fb.index(bx + (lane & 3), by + (lane >> 2))];
        if (!hit[lane]) {
            record = PixelRecord{};
            continue;
        }
        record.object = h.geomID[lane];
        record.primitive = h.primID[lane];
        record.intensity = color.intensity[lane];
        record.facing = s.facing[lane];
        record.band = bandOf(color.intensity[lane], c.constants.toon);
        record.silhouette = s.silhouette[lane] != 0;
        record.shadowed = shadowed[lane] != 0;
        record.intensityUnshadowed = s.intensity[lane];
    }
}

}  // namespace

ShadingContext makeShadingContext(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera,
                                  bool shadows, bool clampSamples, bool keepRecords) {
    ShadingContext c{traced.scene, PrimaryRayGrid(camera, scene.image.width, scene.image.height, scene.image.samples)};
    const glm::mat4 view = camera.view();
    c.constants.view = view;
    c.constants.lightView = view * scene.light.position;
    c.constants.toon = scene.toon;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        ShadingObject data;
        // The seed's vertex shader: fragNormal = mat3(transpose(inverse(vm))) * vertexNormal.
        data.normalMatrix = glm::mat3(glm::transpose(glm::inverse(view * object.model)));
        data.normals = object.mesh->normals.data();
        data.triangles = object.mesh->triangles.data();
        data.material = object.material;
        c.objects.push_back(data);
    }
    ShadowSetup& shadow = c.shadowSetup;
    shadow.viewToWorld = glm::inverse(glm::mat3(view));  // a user's view matrix need not be rigid
    shadow.lightWorld = glm::vec3(scene.light.position);
    shadow.towardsPoint = scene.toon.lighting == LightingMode::Point && c.constants.lightView.w != 0.0f;
    // In seed mode, or for a directional light, every point sees the light in the same direction.
    const glm::vec3 toLightView = lightDirectionView(c.constants.lightView, glm::vec3(0.0f), scene.toon.lighting);
    shadow.fixedDirection = glm::normalize(shadow.viewToWorld * toLightView);
    // About 170 float ulps of the largest coordinate: above the rounding of any hit point.
    shadow.epsilon = traced.scale * 2e-5f;
    c.background = scene.image.background;
    c.shadows = shadows;
    c.width = scene.image.width;
    c.height = scene.image.height;
    c.samples = scene.image.samples;
    c.clampSamples = clampSamples;
    c.keepRecords = keepRecords;
    return c;
}

void renderTile(const ShadingContext& c, int x0, int y0, Framebuffer& fb, TileCounters& counters) {
    const LaneKernels& kernels = laneKernels();
    const int x1 = std::min(x0 + kTileSize, c.width);
    const int y1 = std::min(y0 + kTileSize, c.height);
    const int s = c.samples;
    const float weight = 1.0f / float(s * s);
    const int centreSample = s / 2;
    const glm::vec4 background(c.background, 0.0f);
    constexpr int kPackets = (kTileSize / 4) * (kTileSize / 4);
    PacketPixels pixels[kPackets] = {};

    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[N];
    alignas(64) int hit[N];
    alignas(64) int shadowed[N];
    PacketSurface surface;
    PacketColor color;
    RTCIntersectContext context = coherentContext();
    const PacketHits hits{rh.ray.org_x, rh.ray.org_y, rh.ray.org_z, rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z,
                          rh.ray.tfar,  rh.hit.u,     rh.hit.v,     rh.hit.geomID, rh.hit.primID, hit};

    for (int sy = 0; sy < s; ++sy) {
        for (int sx = 0; sx < s; ++sx) {
            const bool recordThis = c.keepRecords && sx == centreSample && sy == centreSample;
            for (int p = 0; p < kPackets; ++p) {
                const int bx = x0 + 4 * (p % (kTileSize / 4)), by = y0 + 4 * (p / (kTileSize / 4));
                if (bx >= x1 || by >= y1) continue;
                const int live = fillPrimaryPacket(kernels, c.grid, bx, by, sx, sy, rh, valid);
                rtcIntersect16(valid, c.scene, &context, &rh);
                counters.primaryRays += std::size_t(live);

                int anyHit = 0;
                for (int lane = 0; lane < N; ++lane) {
                    hit[lane] = valid[lane] && rh.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID ? -1 : 0;
                    shadowed[lane] = 0;
                    anyHit |= hit[lane];
                }
                if (anyHit) {
                    shadeSurface(c.constants, c.objects.data(), hits, surface);
                    if (c.shadows) traceShadows(c, surface, hit, rh.hit, shadowed, counters);
                    toonColor(c.constants, surface, shadowed, color);
                }
                kernels.accumulate(color, hit, background, c.clampSamples, weight, pixels[p]);
                if (recordThis) writeRecords(c, surface, color, valid, hit, shadowed, rh.hit, bx, by, fb);
            }
        }
    }
    for (int p = 0; p < kPackets; ++p) {
        const int bx = x0 + 4 * (p % (kTileSize / 4)), by = y0 + 4 * (p / (kTileSize / 4));
        const PacketPixels& px = pixels[p];
        for (int lane = 0; lane < N; ++lane) {
            const int x = bx + (lane & 3), y = by + (lane >> 2);
            if (x < x1 && y < y1) fb.color[fb.index(x, y)] = glm::vec4(px.r[lane], px.g[lane], px.b[lane], px.a[lane]);
        }
    }
}

}  // namespace celray
