#include "tracer/embree/geometry_plan.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/embree/packet_shading.hpp"

namespace celray {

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
        const bool instance = rule == Instancing::Always || (rule == Instancing::Auto && users[mesh] >= kInstanceFromObjects);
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

std::size_t estimateBytes(const Scene& scene, const GeometryPlan& plan) {
    const double triangles = double(plan.bakedTriangles) + double(plan.sharedTriangles);
    const double vertices = double(plan.bakedVertices) + double(plan.sharedVertices);
    const double bytes = triangles * kBvhBytesPerTriangle + vertices * kBytesPerVertex +
                         double(plan.instances) * kBytesPerInstance + double(scene.objects.size()) * kBytesPerObject +
                         double(framebufferBytes(scene.image.width, scene.image.height));
    return bytes < 1.8e19 ? std::size_t(bytes) : SIZE_MAX;
}

void checkMemory(const Scene& scene, const GeometryPlan& plan, std::size_t need, std::size_t limit) {
    MemoryLimit have{limit, "the build's memory limit"};
    if (limit == 0) {
        if (const char* text = std::getenv("CELRAY_MEMORY_LIMIT"); text && *text) {
            have = {parseSize(text), "CELRAY_MEMORY_LIMIT"};
            if (have.bytes == 0)
                throw Error(std::string("CELRAY_MEMORY_LIMIT: '") + text + "' is not a size (bytes, or a number with K, M, G or T)");
        } else {
            have = availableMemory();
        }
    }
    if (need <= have.bytes) return;
    const std::size_t triangles = plan.bakedTriangles + plan.sharedTriangles;
    throw fileError(scene.source, "the scene needs about " + humanBytes(double(need)) + " to trace (" +
                                      std::to_string(scene.objects.size()) + " objects, " + std::to_string(triangles) +
                                      " triangles in the BVH, " + std::to_string(plan.instances) + " instances), more than " +
                                      have.what + ", " + humanBytes(double(have.bytes)) +
                                      "; set CELRAY_MEMORY_LIMIT (e.g. CELRAY_MEMORY_LIMIT=64G) to allow more");
}

}  // namespace celray
