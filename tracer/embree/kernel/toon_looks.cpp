#include "tracer/embree/kernel/toon_looks.hpp"

#include <algorithm>
#include <vector>

namespace celray {

void addToonLooks(const Scene& scene, ShadingContext& c) {
    if (!scene.toon.model || !scene.anyToonOverrides()) return;
    // Look 0 is the scene's own model; each further model gets a look once, by address (the
    // Scene holds every override resolved, so one address is one model).
    std::vector<const ToonModel*> models{&*scene.toon.model};
    c.looks.push_back(c.constants);
    for (const SceneObject& object : scene.objects) {
        std::vector<std::uint32_t> slots;
        for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot) {
            const ToonModel* model = scene.toonModelOf(object, slot);
            const auto found = std::find(models.begin(), models.end(), model);
            slots.push_back(std::uint32_t(found - models.begin()));
            if (found != models.end()) continue;
            models.push_back(model);
            c.looks.push_back(c.constants);
            c.looks.back().toon.model = *model;
        }
        c.objectLooks.push_back(std::move(slots));
    }
}

void toonColorByLook(const ShadingContext& c, const PacketHits& hits, const PacketSurface& s, const int* shadowed, std::uint32_t* look,
                     PacketColor& scratch, PacketColor& out) {
    constexpr std::uint32_t kNone = ~0u;
    std::uint32_t first = kNone;
    bool several = false;
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        look[lane] = 0;
        if (!hits.hit[lane]) continue;
        const ShadingObject& object = c.objects[hits.object[lane]];
        const std::vector<std::uint32_t>& slots = c.objectLooks[hits.object[lane]];
        const std::uint32_t slot = object.slots ? object.slots[hits.primitive[lane]] : 0u;
        look[lane] = slots[slot < slots.size() ? slot : 0u];
        if (first == kNone) first = look[lane];
        several |= look[lane] != first;
    }
    toonColor(c.looks[first == kNone ? 0u : first], s, shadowed, out);
    if (!several) return;
    for (std::uint32_t k = 0; k < std::uint32_t(c.looks.size()); ++k) {
        if (k == first) continue;
        bool any = false;
        for (int lane = 0; lane < kShadeLanes; ++lane) any |= hits.hit[lane] && look[lane] == k;
        if (!any) continue;
        toonColor(c.looks[k], s, shadowed, scratch);
        for (int lane = 0; lane < kShadeLanes; ++lane)
            if (hits.hit[lane] && look[lane] == k) {
                out.r[lane] = scratch.r[lane], out.g[lane] = scratch.g[lane], out.b[lane] = scratch.b[lane];
                out.intensity[lane] = scratch.intensity[lane];
            }
    }
}

}  // namespace celray
