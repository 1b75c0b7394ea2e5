#include "toon/raster/transparent_order.hpp"

#include <algorithm>
#include <tuple>

namespace celray::raster {

namespace {

std::uint32_t slotOf(const SceneObject& object, std::size_t triangle) {
    return object.hasMaterialSlots() ? object.mesh->materialSlots[triangle] : 0;
}

struct Entry {
    float depth;  // -z in view space: larger is farther
    std::uint32_t object, triangle;
};

}  // namespace

bool hasTransparency(const Scene& scene) {
    for (const SceneObject& object : scene.objects) {
        if (object.material.opacity < 1.0f) return true;
        for (const Material& m : object.materials)
            if (m.opacity < 1.0f) return true;
    }
    return false;
}

TransparentOrder sortTransparentTriangles(const Scene& scene, const glm::mat4& view, const std::vector<std::size_t>& meshOfObject,
                                          std::size_t meshCount) {
    std::vector<Entry> entries;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        if (!object.mesh) continue;
        const glm::mat4 modelView = view * object.model;
        const TriangleMesh& mesh = *object.mesh;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            if (!(object.materialFor(slotOf(object, t)).opacity < 1.0f)) continue;
            const glm::uvec3& v = mesh.triangles[t];
            const glm::vec3 centroid = (mesh.positions[v.x] + mesh.positions[v.y] + mesh.positions[v.z]) / 3.0f;
            entries.push_back({-(modelView * glm::vec4(centroid, 1.0f)).z, std::uint32_t(i), std::uint32_t(t)});
        }
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return std::make_tuple(-a.depth, a.object, a.triangle) < std::make_tuple(-b.depth, b.object, b.triangle);
    });
    TransparentOrder order;
    order.meshTriangles.resize(meshCount);
    for (const Entry& e : entries) {
        const SceneObject& object = scene.objects[e.object];
        const std::uint32_t slot = slotOf(object, e.triangle);
        const std::size_t mesh = meshOfObject[e.object];
        std::vector<glm::uvec3>& list = order.meshTriangles[mesh];
        list.push_back(object.mesh->triangles[e.triangle]);
        // Consecutive triangles of one object and slot are one draw: they lie side by side in the list.
        if (!order.draws.empty() && order.draws.back().object == e.object && order.draws.back().slot == slot) {
            ++order.draws.back().count;
            continue;
        }
        order.draws.push_back({e.object, slot, mesh, std::uint32_t(list.size() - 1), 1u, std::clamp(object.materialFor(slot).opacity, 0.0f, 1.0f)});
    }
    return order;
}

}  // namespace celray::raster
