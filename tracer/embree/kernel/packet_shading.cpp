#include "tracer/embree/kernel/packet_shading.hpp"

#include "tracer/embree/kernel/lane_kernels.hpp"
#include <celray/toon_model.hpp>

namespace celray {

namespace {

constexpr std::uint32_t kNoObject = 0xFFFFFFFFu;
constexpr int kLocality = 3;  // into L1 (prefetcht0); measured no worse than L2 hints

const LaneKernels& variantAt(int variant) {
    const auto& all = laneKernelVariants();
    return variant >= 0 && std::size_t(variant) < all.size() ? *all[std::size_t(variant)] : *all.front();
}

// The object a lane hit. The one place a hit is mapped to its object's data, so that a change
// of where the object comes from (an instance id, say) is made here.
inline const ShadingObject& laneObject(const ShadingObject* objects, const PacketHits& hits, int lane) {
    return objects[hits.object[lane]];
}

// The one material every hit lane of a packet on `object` shares, or null when they differ.
const Material* sharedMaterial(const ShadingObject& object, const PacketHits& hits) {
    if (!object.slots) return &object.material;
    std::uint32_t slot = kNoObject;
    for (int i = 0; i < kShadeLanes; ++i) {
        if (!hits.hit[i]) continue;
        const std::uint32_t s = object.slots[hits.primitive[i]];
        if (slot == kNoObject) slot = s;
        if (s != slot) return nullptr;
    }
    return &object.slotMaterials[slot];
}

void gatherMaterials(const ShadingObject* objects, const PacketHits& hits, PacketSurface& out) {
    for (int i = 0; i < kShadeLanes; ++i) {
        const Material material = hits.hit[i] ? triangleMaterial(laneObject(objects, hits, i), hits.primitive[i]) : Material{};
        out.ambientR[i] = material.ambientColor.r;
        out.ambientG[i] = material.ambientColor.g;
        out.ambientB[i] = material.ambientColor.b;
        out.diffuseR[i] = material.diffuseColor.r;
        out.diffuseG[i] = material.diffuseColor.g;
        out.diffuseB[i] = material.diffuseColor.b;
        out.shininess[i] = material.shininess;
    }
}

// Scalar: the loads go to scattered addresses and the vector units would gain nothing. A packet
// usually lies on one object and one material; then its matrix and material are broadcast by the
// kernel instead.
void gather(const ShadingObject* objects, const PacketHits& hits, const PacketTriangles& tris, GatheredLanes& g,
            PacketSurface& out) {
    int firstLane = -1;
    bool shared = true;
    for (int i = 0; i < kShadeLanes; ++i) {
        if (!hits.hit[i]) continue;
        if (firstLane < 0) firstLane = i;
        shared = shared && hits.object[i] == hits.object[firstLane];
    }
    g.shared = shared && firstLane >= 0 ? &laneObject(objects, hits, firstLane) : nullptr;
    g.material = g.shared ? sharedMaterial(*g.shared, hits) : nullptr;
    if (!g.material) gatherMaterials(objects, hits, out);
    // One object whose vertex indices times three fit a 32-bit gather index: the kernel gathers.
    g.vertices = g.shared && g.shared->vertexCount > 0 && g.shared->vertexCount < (std::size_t(1) << 29) ? &tris : nullptr;
    if (g.vertices) return;
    for (int i = 0; i < kShadeLanes; ++i) {
        if (!hits.hit[i]) {
            for (int k = 0; k < 9; ++k) g.normals[k][i] = 0.0f;
            g.u[i] = g.v[i] = 0.0f;
            continue;
        }
        const glm::vec3* normals = laneObject(objects, hits, i).normals;
        const glm::vec3 n[3] = {normals[tris.x[i]], normals[tris.y[i]], normals[tris.z[i]]};
        for (int k = 0; k < 3; ++k) {
            g.normals[3 * k][i] = n[k].x;
            g.normals[3 * k + 1][i] = n[k].y;
            g.normals[3 * k + 2][i] = n[k].z;
        }
        g.u[i] = hits.u[i];
        g.v[i] = hits.v[i];
    }
    if (g.shared) return;
    for (int i = 0; i < kShadeLanes; ++i) {
        const bool hit = hits.hit[i] != 0;
        const ShadingObject* object = hit ? &laneObject(objects, hits, i) : nullptr;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) g.m[3 * c + r][i] = hit ? object->normalMatrix[c][r] : 0.0f;
    }
}

}  // namespace

std::vector<std::string> shadingVariants() {
    std::vector<std::string> names;
    for (const LaneKernels* k : laneKernelVariants()) names.emplace_back(k->name);
    return names;
}

void prefetchTriangles(const ShadingObject* objects, const PacketHits& hits) {
    for (int i = 0; i < kShadeLanes; ++i)
        if (hits.hit[i]) {
            const ShadingObject& object = laneObject(objects, hits, i);
            __builtin_prefetch(&object.triangles[hits.primitive[i]], 0, kLocality);
            if (object.slots) __builtin_prefetch(&object.slots[hits.primitive[i]], 0, kLocality);
        }
}

void fetchTriangles(const ShadingObject* objects, const PacketHits& hits, PacketTriangles& out) {
    for (int i = 0; i < kShadeLanes; ++i) {
        if (!hits.hit[i]) {
            out.x[i] = out.y[i] = out.z[i] = 0;
            continue;
        }
        const ShadingObject& object = laneObject(objects, hits, i);
        const glm::uvec3 tri = object.triangles[hits.primitive[i]];
        out.x[i] = tri.x;
        out.y[i] = tri.y;
        out.z[i] = tri.z;
        __builtin_prefetch(&object.normals[tri.x], 0, kLocality);
        __builtin_prefetch(&object.normals[tri.y], 0, kLocality);
        __builtin_prefetch(&object.normals[tri.z], 0, kLocality);
    }
}

void shadeSurface(const ShadingConstants& constants, const ShadingObject* objects, const PacketHits& hits,
                  const PacketTriangles& triangles, PacketSurface& out, int variant) {
    GatheredLanes g;
    gather(objects, hits, triangles, g, out);
    variantAt(variant).shade(constants, hits, g, out);
}

void shadeSurface(const ShadingConstants& constants, const ShadingObject* objects, const PacketHits& hits,
                  PacketSurface& out, int variant) {
    PacketTriangles triangles;
    fetchTriangles(objects, hits, triangles);
    shadeSurface(constants, objects, hits, triangles, out, variant);
}

void toonColor(const ShadingConstants& constants, const PacketSurface& surface, const int* shadowed, PacketColor& out,
               int variant) {
    variantAt(variant).color(constants, surface, shadowed, out);
}

}  // namespace celray
