#include "tracer/tile_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "toon/shading/toon_shading.hpp"

namespace celray {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct LaneShading {
    HitRecord hit;
    ToonSample sample;
    glm::vec3 worldPosition;
    glm::vec3 geometricNormal;
    unsigned object;
    unsigned primitive;
};

// Debian's Embree keeps its internal asserts on: an inactive lane must still hold a valid ray.
void disableLane(RTCRay16& ray, int lane) {
    ray.org_x[lane] = ray.org_y[lane] = ray.org_z[lane] = 0.0f;
    ray.dir_x[lane] = ray.dir_y[lane] = 0.0f;
    ray.dir_z[lane] = 1.0f;
    ray.tnear[lane] = 0.0f;
    ray.tfar[lane] = -kInf;
    ray.time[lane] = 0.0f;
    ray.mask[lane] = 0xFFFFFFFFu;
    ray.id[lane] = unsigned(lane);
    ray.flags[lane] = 0;
}

void setRay(RTCRay16& ray, int lane, const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) {
    ray.org_x[lane] = org.x;
    ray.org_y[lane] = org.y;
    ray.org_z[lane] = org.z;
    ray.dir_x[lane] = dir.x;
    ray.dir_y[lane] = dir.y;
    ray.dir_z[lane] = dir.z;
    ray.tnear[lane] = tnear;
    ray.tfar[lane] = tfar;
    ray.time[lane] = 0.0f;
    ray.mask[lane] = 0xFFFFFFFFu;
    ray.id[lane] = unsigned(lane);
    ray.flags[lane] = 0;
}

RTCIntersectContext coherentContext() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return context;
}

void shadeLane(const ShadingContext& c, const RTCRayHit16& rh, int lane, LaneShading& out) {
    out.object = rh.hit.geomID[lane];
    out.primitive = rh.hit.primID[lane];
    const ObjectShadingData& object = c.objects[out.object];
    const glm::uvec3 tri = object.triangles[out.primitive];
    const float u = rh.hit.u[lane], v = rh.hit.v[lane];
    const glm::vec3 normal = (1.0f - u - v) * object.normals[tri.x] + u * object.normals[tri.y] + v * object.normals[tri.z];
    const float t = rh.ray.tfar[lane];
    out.worldPosition = glm::vec3(rh.ray.org_x[lane], rh.ray.org_y[lane], rh.ray.org_z[lane]) +
                        t * glm::vec3(rh.ray.dir_x[lane], rh.ray.dir_y[lane], rh.ray.dir_z[lane]);
    out.geometricNormal = glm::vec3(rh.hit.Ng_x[lane], rh.hit.Ng_y[lane], rh.hit.Ng_z[lane]);
    out.hit.normalView = object.normalMatrix * normal;
    out.hit.positionView = glm::vec3(c.view * glm::vec4(out.worldPosition, 1.0f));
    out.hit.lightView = c.lightView;
    out.hit.shadowed = false;
    out.sample = shadeToon(out.hit, c.materials[out.object], c.toon);
}

// Shadow rays for the lanes whose look a blocked light would change: lit and not on the line.
void traceShadows(const ShadingContext& c, const int* hitValid, LaneShading* lanes, const glm::mat3& viewToWorld,
                  TileCounters& counters) {
    alignas(64) int valid[kPacketSize];
    alignas(64) RTCRay16 shadow;
    int active = 0;
    for (int lane = 0; lane < kPacketSize; ++lane) {
        LaneShading& s = lanes[lane];
        valid[lane] = 0;
        if (!hitValid[lane] || s.sample.silhouette || !(s.sample.intensity > 0.0f)) {
            disableLane(shadow, lane);
            continue;
        }
        const glm::vec3 toLightView = lightDirectionView(c.lightView, s.hit.positionView, c.lighting);
        const glm::vec3 toLight = glm::normalize(viewToWorld * toLightView);
        float tfar = kInf;
        if (c.lighting == LightingMode::Point && c.lightView.w != 0.0f) {
            // A segment to a point light: occluders beyond it cast no shadow.
            tfar = glm::length(c.lightWorld - s.worldPosition) * (1.0f - 1e-4f);
        }
        // Offset along the geometric normal, to the side the light is on, by an amount that scales
        // with the scene so it stays above float rounding of the hit point.
        const glm::vec3 ng = glm::normalize(s.geometricNormal);
        const float side = glm::dot(ng, toLight) >= 0.0f ? 1.0f : -1.0f;
        setRay(shadow, lane, s.worldPosition + ng * (side * c.shadowEpsilon), toLight, 0.0f, tfar);
        valid[lane] = -1;
        ++active;
    }
    if (active == 0) return;
    RTCIntersectContext context = coherentContext();
    rtcOccluded16(valid, c.scene, &context, &shadow);
    counters.shadowRays += std::size_t(active);
    for (int lane = 0; lane < kPacketSize; ++lane) {
        if (!valid[lane] || shadow.tfar[lane] != -kInf) continue;  // Embree sets tfar = -inf when occluded
        LaneShading& s = lanes[lane];
        s.hit.shadowed = true;
        s.sample = shadeToon(s.hit, c.materials[s.object], c.toon);
    }
}

}  // namespace

ShadingContext makeShadingContext(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera,
                                  bool shadows, bool clampSamples, bool keepRecords) {
    ShadingContext c;
    c.scene = traced.scene;
    c.camera = &camera;
    c.view = camera.view();
    c.lightView = c.view * scene.light.position;
    c.lightWorld = glm::vec3(scene.light.position);
    c.lighting = scene.toon.lighting;
    c.toon = scene.toon;
    c.background = scene.image.background;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        ObjectShadingData data;
        // The seed's vertex shader: fragNormal = mat3(transpose(inverse(vm))) * vertexNormal.
        data.normalMatrix = glm::mat3(glm::transpose(glm::inverse(c.view * object.model)));
        data.normals = object.mesh->normals.data();
        data.triangles = object.mesh->triangles.data();
        c.objects.push_back(data);
        c.materials.push_back(object.material);
    }
    c.shadows = shadows;
    // About 170 float ulps of the largest coordinate: above the rounding of any hit point.
    c.shadowEpsilon = traced.scale * 2e-5f;
    c.width = scene.image.width;
    c.height = scene.image.height;
    c.samples = scene.image.samples;
    c.clampSamples = clampSamples;
    c.keepRecords = keepRecords;
    return c;
}

void renderTile(const ShadingContext& c, int x0, int y0, Framebuffer& fb, TileCounters& counters) {
    const int x1 = std::min(x0 + kTileSize, c.width);
    const int y1 = std::min(y0 + kTileSize, c.height);
    const int s = c.samples;
    const float weight = 1.0f / float(s * s);
    const int centreSample = s / 2;
    const glm::mat3 viewToWorld = glm::inverse(glm::mat3(c.view));  // a user's view matrix need not be rigid
    glm::vec4 accumulated[kTileSize * kTileSize];
    std::fill(std::begin(accumulated), std::end(accumulated), glm::vec4(0.0f));

    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[kPacketSize];
    LaneShading lanes[kPacketSize];
    RTCIntersectContext context = coherentContext();

    for (int sy = 0; sy < s; ++sy) {
        for (int sx = 0; sx < s; ++sx) {
            const double offsetX = (sx + 0.5) / s, offsetY = (sy + 0.5) / s;
            const bool recordThis = c.keepRecords && sx == centreSample && sy == centreSample;
            for (int by = y0; by < y1; by += 4) {
                for (int bx = x0; bx < x1; bx += 4) {
                    int active = 0;
                    for (int lane = 0; lane < kPacketSize; ++lane) {
                        const int x = bx + (lane & 3), y = by + (lane >> 2);
                        if (x >= x1 || y >= y1) {
                            valid[lane] = 0;
                            disableLane(rh.ray, lane);
                        } else {
                            // Image row y is OpenGL window row height - 1 - y.
                            const PrimaryRay ray = c.camera->ray(x + offsetX, (c.height - 1 - y) + offsetY);
                            setRay(rh.ray, lane, ray.origin, ray.direction, 0.0f, 1.0f);
                            valid[lane] = -1;
                            ++active;
                        }
                        rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
                        rh.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
                        rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
                    }
                    rtcIntersect16(valid, c.scene, &context, &rh);
                    counters.primaryRays += std::size_t(active);

                    int hitValid[kPacketSize];
                    for (int lane = 0; lane < kPacketSize; ++lane) {
                        hitValid[lane] = valid[lane] && rh.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
                        if (hitValid[lane]) shadeLane(c, rh, lane, lanes[lane]);
                    }
                    if (c.shadows) traceShadows(c, hitValid, lanes, viewToWorld, counters);

                    for (int lane = 0; lane < kPacketSize; ++lane) {
                        if (!valid[lane]) continue;
                        const int x = bx + (lane & 3), y = by + (lane >> 2);
                        glm::vec4 color(c.background, 0.0f);
                        if (hitValid[lane]) color = glm::vec4(lanes[lane].sample.color, 1.0f);
                        if (c.clampSamples) color = glm::clamp(color, 0.0f, 1.0f);
                        accumulated[(y - y0) * kTileSize + (x - x0)] += color * weight;
                        if (!recordThis) continue;
                        PixelRecord& record = fb.records[fb.index(x, y)];
                        if (!hitValid[lane]) { record = PixelRecord{}; continue; }
                        const LaneShading& l = lanes[lane];
                        record.object = l.object;
                        record.primitive = l.primitive;
                        record.intensity = l.sample.intensity;
                        record.facing = l.sample.facing;
                        record.band = l.sample.band;
                        record.silhouette = l.sample.silhouette;
                        record.shadowed = l.hit.shadowed;
                        HitRecord lit = l.hit;
                        lit.shadowed = false;
                        record.intensityUnshadowed = l.hit.shadowed ? shadeToon(lit, c.materials[l.object], c.toon).intensity
                                                                    : l.sample.intensity;
                    }
                }
            }
        }
    }
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) fb.color[fb.index(x, y)] = accumulated[(y - y0) * kTileSize + (x - x0)];
}

}  // namespace celray
