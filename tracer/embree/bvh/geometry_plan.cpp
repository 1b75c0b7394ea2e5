#include "tracer/embree/bvh/geometry_plan.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/embree/kernel/packet_shading.hpp"
#include "tracer/embree/bvh/render_memory.hpp"

namespace celray {

// Measured on the 2-core machine (shared, load 8-10, so +-30 %), celray render at 1920x1080 with
// shadows, a latitude-longitude sphere of 8,960 triangles on a grid, objects sharing it; bvh and
// trace in s (best of three), peak RSS in MB (about 168 of it is the process before loading):
//
//     objects      baked: bvh  trace   RSS      instanced: bvh  trace   RSS
//     1                  0.010 0.109   168                 0.009 0.255   168
//     10                 0.119 0.187   175                 0.010 0.298   168
//     100                0.498 0.258   247                 0.007 0.258   168
//     1,000              9.0   1.16    943                 0.019 1.00    169
//     10,000             (11.5 GB estimated)               0.084 1.64    179
//     100,000            (115 GB: refused)                 0.43  1.47    264   (4.9 s wall)
//     one 1M-triangle sphere, 1 object    0.201 0.136 287     0.355 0.467 287
//     the same, 4 objects                 1.81  0.607 577     0.441 0.897 287
//     scenes/many_objects.json (26)       0.096 0.100 185     0.014 0.191 170
//
// Baked traces up to twice as fast (one level, packet shadow rays); instanced builds in time and
// memory of the distinct meshes. Baking costs ~0.5 us and ~100 bytes per copied triangle, so a
// mesh is instanced from 2^18 copied triangles (kInstanceFromCopiedTriangles), where the build it
// saves passes the tracing it costs; every bundled scene stays baked, image for image the same.

namespace {
// Peak bytes per triangle and per vertex while Embree builds a low-quality BVH (its memory
// monitor's peak over the build, divided by the triangle count; see the measurements below), and
// per instance (its geometry object and its leaf in the top-level BVH).
constexpr double kBvhBytesPerTriangle = 128.0;
constexpr double kBytesPerVertex = 16.0;  // Embree's vertex copy (padded float3)
constexpr double kBytesPerInstance = 400.0;
// Per object, instanced or not: the scene's own SceneObject, the model and the shading tables.
constexpr double kBytesPerObject = sizeof(SceneObject) + sizeof(ShadingObject) + sizeof(glm::mat4) + 2 * sizeof(glm::mat3) + 16;

// "4G", "512M", "1500000000": bytes, or 0 where the text is not a size.
std::size_t parseSize(const std::string& text) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !(value > 0.0) || !std::isfinite(value)) return 0;
    double scale = 1.0;
    const std::string unit = end;
    if (unit == "K" || unit == "k") scale = 1024.0;
    else if (unit == "M" || unit == "m") scale = 1024.0 * 1024.0;
    else if (unit == "G" || unit == "g") scale = 1024.0 * 1024.0 * 1024.0;
    else if (unit == "T" || unit == "t") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
    else if (!unit.empty()) return 0;
    const double bytes = value * scale;
    return bytes < 1.8e19 ? std::size_t(bytes) : 0;
}
}  // namespace

GeometryPlan planGeometry(const Scene& scene, Instancing rule) {
    GeometryPlan plan;
    std::unordered_map<const TriangleMesh*, std::size_t> users;
    for (const SceneObject& object : scene.objects) ++users[object.mesh.get()];
    std::unordered_map<const TriangleMesh*, int> slots;
    plan.sharedSlot.assign(scene.objects.size(), -1);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const TriangleMesh* mesh = scene.objects[i].mesh.get();
        const std::size_t copies = (users[mesh] - 1) * mesh->triangleCount();
        const bool instance = rule == Instancing::Always || (rule == Instancing::Auto && copies >= kInstanceFromCopiedTriangles);
        if (!instance) {
            plan.bakedVertices += mesh->vertexCount();
            plan.bakedTriangles += mesh->triangleCount();
            continue;
        }
        auto [slot, fresh] = slots.try_emplace(mesh, int(plan.shared.size()));
        if (fresh) {
            plan.shared.push_back(mesh);
            plan.sharedVertices += mesh->vertexCount();
            plan.sharedTriangles += mesh->triangleCount();
        }
        plan.sharedSlot[i] = slot->second;
        ++plan.instances;
    }
    return plan;
}

std::size_t geometryBytes(const Scene& scene, const GeometryPlan& plan) {
    const double triangles = double(plan.bakedTriangles) + double(plan.sharedTriangles);
    const double vertices = double(plan.bakedVertices) + double(plan.sharedVertices);
    const double bytes = triangles * kBvhBytesPerTriangle + vertices * kBytesPerVertex +
                         double(plan.instances) * kBytesPerInstance + double(scene.objects.size()) * kBytesPerObject;
    return bytes < 1.8e19 ? std::size_t(bytes) : SIZE_MAX;
}

std::size_t estimateBytes(const Scene& scene, const GeometryPlan& plan) {
    const double bytes = double(geometryBytes(scene, plan)) + double(renderPlaneBytes(scene, false)) + double(lineTopologyBytes(scene));
    return bytes < 1.8e19 ? std::size_t(bytes) : SIZE_MAX;
}

MemoryLimit resolveMemoryLimit(std::size_t limit) {
    if (limit != 0) return {limit, "the build's memory limit"};
    if (const char* text = std::getenv("CELRAY_MEMORY_LIMIT"); text && *text) {
        const MemoryLimit have{parseSize(text), "CELRAY_MEMORY_LIMIT"};
        if (have.bytes == 0) throw Error(std::string("CELRAY_MEMORY_LIMIT: '") + text + "' is not a size (bytes, or a number with K, M, G or T)");
        return have;
    }
    return availableMemory();
}

void checkMemory(const Scene& scene, const GeometryPlan& plan, std::size_t need, const MemoryLimit& have) {
    if (need <= have.bytes) return;
    const std::size_t triangles = plan.bakedTriangles + plan.sharedTriangles;
    throw fileError(scene.source, "the scene needs about " + humanBytes(double(need)) + " to trace (" +
                                      std::to_string(scene.objects.size()) + " objects, " + std::to_string(triangles) +
                                      " triangles in the BVH, " + std::to_string(plan.instances) + " instances), more than " +
                                      have.what + ", " + humanBytes(double(have.bytes)) +
                                      "; set CELRAY_MEMORY_LIMIT (e.g. CELRAY_MEMORY_LIMIT=64G) to allow more");
}

}  // namespace celray
