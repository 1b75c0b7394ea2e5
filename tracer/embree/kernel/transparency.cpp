#include "tracer/embree/kernel/transparency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/kernel/shade_hits.hpp"
#include "tracer/embree/kernel/tile_kernel.hpp"

namespace celray {

namespace {

constexpr int N = kShadeLanes;
constexpr float kInf = std::numeric_limits<float>::infinity();

float clampUnit(float x, bool clamp) { return clamp ? std::clamp(x, 0.0f, 1.0f) : x; }

// Where the same ray goes on past a hit at t: the scene's offset epsilon (world units) beyond it,
// so the surface just met (and a neighbour sharing its edge) is not met again.
float beyond(float t, float dx, float dy, float dz, float epsilon) {
    return t + epsilon / std::sqrt(dx * dx + dy * dy + dz * dz);
}

void clearHits(RTCHit16& hit) {
    std::fill(std::begin(hit.geomID), std::end(hit.geomID), RTC_INVALID_GEOMETRY_ID);
    std::fill(std::begin(hit.instID[0]), std::end(hit.instID[0]), RTC_INVALID_GEOMETRY_ID);
}

bool anyLane(const int* lanes) {
    return std::any_of(lanes, lanes + N, [](int x) { return x != 0; });
}

// Front-to-back over, premultiplied: the layer adds what the layers in front still let through.
struct Stack {
    alignas(64) float r[N] = {}, g[N] = {}, b[N] = {}, a[N] = {};
    void over(int lane, float opacity, float cr, float cg, float cb, bool clamp) {
        const float share = (1.0f - a[lane]) * opacity;
        r[lane] += share * clampUnit(cr, clamp);
        g[lane] += share * clampUnit(cg, clamp);
        b[lane] += share * clampUnit(cb, clamp);
        a[lane] += share;
    }
    void background(int lane, const glm::vec3& bg, bool clamp) {
        const float rest = 1.0f - a[lane];
        r[lane] += rest * clampUnit(bg.r, clamp);
        g[lane] += rest * clampUnit(bg.g, clamp);
        b[lane] += rest * clampUnit(bg.b, clamp);
    }
};

// The scratch of one layer behind the first: the tile's own scratch keeps the first layer's
// surface for the records and passes.
struct Layer {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int hit[N];
    alignas(64) unsigned object[N];
    alignas(64) int shadowed[N], textured[N], occluded[N];
    alignas(64) float reflected[N];
    alignas(64) float opacity[N];
    alignas(64) std::uint32_t look[N];  // each lane's toon look, when objects or materials have their own
    PacketTriangles triangles;
    PacketSurface surface;
    PacketColor color, lookColor;
    PacketHits hits() const {
        return PacketHits{rh.ray.org_x, rh.ray.org_y, rh.ray.org_z, rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z, rh.ray.tfar,
                          rh.hit.u,     rh.hit.v,     object,       rh.hit.primID, hit};
    }
};

}  // namespace

void laneOpacity(const ShadingObject* objects, const std::uint32_t* object, const std::uint32_t* primitive,
                 const int* hit, float* opacity) {
    for (int lane = 0; lane < N; ++lane)
        opacity[lane] = hit[lane] ? std::clamp(triangleMaterial(objects[object[lane]], primitive[lane]).opacity, 0.0f, 1.0f) : 1.0f;
}

bool anyLaneTransparent(const ShadingObject* objects, const std::uint32_t* object, const std::uint32_t* primitive, const int* hit) {
    for (int lane = 0; lane < N; ++lane)
        if (hit[lane] && triangleMaterial(objects[object[lane]], primitive[lane]).opacity < 1.0f) return true;
    return false;
}

bool anyTransparent(const std::vector<ShadingObject>& objects) {
    for (const ShadingObject& object : objects) {
        if (object.material.opacity < 1.0f) return true;
        for (const Material& m : object.slotMaterials)
            if (m.opacity < 1.0f) return true;
    }
    return false;
}

void compositeLayers(const ShadingContext& c, const RTCRayHit16& first, const int* hit, const unsigned* object,
                     const PacketColor& firstColor, bool clamp, int bx, int by, int sx, int sy, PacketPixels& out,
                     TileCounters& counters) {
    Stack stack;
    alignas(64) int live[N];
    alignas(64) float nextNear[N];
    alignas(64) float opacity[N];
    laneOpacity(c.objects.data(), object, first.hit.primID, hit, opacity);
    for (int lane = 0; lane < N; ++lane) {
        live[lane] = 0;
        if (!hit[lane]) {
            stack.background(lane, c.background, clamp);
            continue;
        }
        stack.over(lane, opacity[lane], firstColor.r[lane], firstColor.g[lane], firstColor.b[lane], clamp);
        if (opacity[lane] < 1.0f && stack.a[lane] < kStopAlpha) {
            live[lane] = -1;
            nextNear[lane] = beyond(first.ray.tfar[lane], first.ray.dir_x[lane], first.ray.dir_y[lane], first.ray.dir_z[lane],
                                    c.shadowSetup.epsilon);
        }
    }
    const LaneKernels& kernels = laneKernels();
    Layer layer;
    alignas(64) int valid[N];
    RTCIntersectContext context = coherentContext();  // the packet's neighbouring pixels, still
    for (int depth = 1; depth < kMaxLayers && anyLane(live); ++depth) {
        // The primary rays again, bit for bit, each live lane starting beyond its last hit.
        fillPrimaryPacket(kernels, c.grid, bx, by, sx, sy, layer.rh, valid);
        int active = 0;
        for (int lane = 0; lane < N; ++lane) {
            if (!live[lane]) continue;
            layer.rh.ray.tnear[lane] = std::max(layer.rh.ray.tnear[lane], nextNear[lane]);
            ++active;
        }
        clearHits(layer.rh.hit);
        rtcIntersect16(live, c.scene, &context, &layer.rh);
        counters.primaryRays += std::size_t(active);
        const bool anyHit = kernels.hitMask(live, layer.rh.hit.geomID, layer.hit) != 0;
        if (anyHit) {
            resolvePacketHits(*c.instances, live, layer.rh.hit, layer.object);
            fetchTriangles(c.objects.data(), layer.hits(), layer.triangles);
            shadeHits(c, layer.hits(), layer.triangles, layer.rh, bx, by, sx, sy, layer.surface, layer.color, layer.shadowed,
                      layer.textured, layer.occluded, layer.reflected, layer.look, layer.lookColor, counters);
            laneOpacity(c.objects.data(), layer.object, layer.rh.hit.primID, layer.hit, layer.opacity);
        }
        for (int lane = 0; lane < N; ++lane) {
            if (!live[lane]) continue;
            if (!layer.hit[lane]) {
                stack.background(lane, c.background, clamp);
                live[lane] = 0;
                continue;
            }
            stack.over(lane, layer.opacity[lane], layer.color.r[lane], layer.color.g[lane], layer.color.b[lane], clamp);
            if (layer.opacity[lane] < 1.0f && stack.a[lane] < kStopAlpha)
                nextNear[lane] = beyond(layer.rh.ray.tfar[lane], layer.rh.ray.dir_x[lane], layer.rh.ray.dir_y[lane],
                                        layer.rh.ray.dir_z[lane], c.shadowSetup.epsilon);
            else
                live[lane] = 0;
        }
    }
    for (int lane = 0; lane < N; ++lane) {
        out.r[lane] = clampUnit(stack.r[lane], clamp);
        out.g[lane] = clampUnit(stack.g[lane], clamp);
        out.b[lane] = clampUnit(stack.b[lane], clamp);
        out.a[lane] = clampUnit(stack.a[lane], clamp);
    }
}

void accumulateComposite(const PacketPixels& sample, float weight, bool first, PacketPixels& pixels) {
    for (int lane = 0; lane < N; ++lane) {
        pixels.r[lane] = (first ? 0.0f : pixels.r[lane]) + sample.r[lane] * weight;
        pixels.g[lane] = (first ? 0.0f : pixels.g[lane]) + sample.g[lane] * weight;
        pixels.b[lane] = (first ? 0.0f : pixels.b[lane]) + sample.b[lane] * weight;
        pixels.a[lane] = (first ? 0.0f : pixels.a[lane]) + sample.a[lane] * weight;
    }
}

std::size_t lightTransmitted(const ShadingContext& c, const RTCRay16& ray, int* shadowed) {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int live[N];
    alignas(64) unsigned object[N];
    float transmitted[N];
    for (int lane = 0; lane < N; ++lane) {
        live[lane] = shadowed[lane] ? -1 : 0;
        transmitted[lane] = 1.0f;
    }
    rh.ray = ray;
    std::size_t traced = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int depth = 0; depth < kMaxLayers && anyLane(live); ++depth) {
        for (int lane = 0; lane < N; ++lane) {
            rh.ray.tfar[lane] = live[lane] ? ray.tfar[lane] : -kInf;
            if (live[lane]) ++traced;
        }
        clearHits(rh.hit);
        rtcIntersect16(live, c.scene, &context, &rh);
        resolvePacketHits(*c.instances, live, rh.hit, object);
        for (int lane = 0; lane < N; ++lane) {
            if (!live[lane]) continue;
            if (object[lane] == RTC_INVALID_GEOMETRY_ID) {  // past every surface: the light arrives
                shadowed[lane] = 0;
                live[lane] = 0;
                continue;
            }
            const float opacity = std::clamp(triangleMaterial(c.objects[object[lane]], rh.hit.primID[lane]).opacity, 0.0f, 1.0f);
            transmitted[lane] *= 1.0f - opacity;
            if (transmitted[lane] < kShadowTransmittance) {
                live[lane] = 0;  // stays shadowed
                continue;
            }
            rh.ray.tnear[lane] = beyond(rh.ray.tfar[lane], ray.dir_x[lane], ray.dir_y[lane], ray.dir_z[lane], c.shadowSetup.epsilon);
        }
    }
    return traced;  // lanes still live after kMaxLayers surfaces stay shadowed
}

}  // namespace celray
