#include "toon/scene/scene_names.hpp"

#include <algorithm>
#include <map>

namespace celray {

std::string objectName(const Scene& scene, std::size_t object) {
    const std::string& given = scene.objects[object].name;
    return given.empty() ? "object" + std::to_string(object) : given;
}

std::uint32_t MaterialNames::of(const Scene& scene, std::size_t object, std::uint32_t triangle) const {
    const SceneObject& o = scene.objects[object];
    const std::vector<std::uint32_t>& slots = slotIndex[object];
    const std::uint32_t slot = o.hasMaterialSlots() ? o.mesh->slotOf(triangle) : 0u;
    // A slot beyond the object's list shades with `material`, as materialFor() does: slot 0's name.
    return slot < slots.size() ? slots[slot] : slots[0];
}

MaterialNames materialNames(const Scene& scene) {
    MaterialNames out;
    std::map<std::string, std::uint32_t> index;
    const auto intern = [&](const std::string& name) {
        const auto [it, added] = index.emplace(name, std::uint32_t(out.names.size()));
        if (added) out.names.push_back(name);
        return it->second;
    };
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const std::vector<std::string> fileNames = object.mesh ? object.mesh->materialNames : std::vector<std::string>{};
        const std::size_t slots = object.hasMaterialSlots() ? std::max<std::size_t>(object.materials.size(), 1) : 1;
        std::vector<std::uint32_t>& table = out.slotIndex.emplace_back();
        for (std::size_t slot = 0; slot < slots; ++slot) {
            // One material for a whole mesh of several named slots is none of those names.
            const bool named = slot < fileNames.size() && !fileNames[slot].empty() && (slots > 1 || fileNames.size() == 1);
            table.push_back(intern(named ? fileNames[slot] : objectName(scene, i) + "/material" + std::to_string(slot)));
        }
    }
    return out;
}

}  // namespace celray
