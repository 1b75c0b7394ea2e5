#include "toon/raster/slot_ranges.hpp"

namespace celray::raster {

SlotOrder groupBySlot(const TriangleMesh& mesh) {
    SlotOrder order;
    const std::vector<std::uint32_t>& slots = mesh.materialSlots;
    if (slots.empty()) {
        order.ranges.push_back({0, 0, std::uint32_t(mesh.triangleCount())});
        return order;
    }
    // A counting sort: stable, so each slot keeps the mesh's triangle order (and with it the order
    // in which equal-depth fragments meet the depth test).
    std::vector<std::uint32_t> start(mesh.slotCount() + 1, 0);
    for (const std::uint32_t s : slots) ++start[s + 1];
    for (std::size_t s = 1; s < start.size(); ++s) start[s] += start[s - 1];
    for (std::uint32_t s = 0; s + 1 < start.size(); ++s)
        if (start[s + 1] > start[s]) order.ranges.push_back({s, start[s], start[s + 1] - start[s]});
    order.triangles.resize(mesh.triangleCount());
    order.meshTriangle.resize(mesh.triangleCount());
    for (std::size_t t = 0; t < slots.size(); ++t) {
        const std::uint32_t at = start[slots[t]]++;
        order.triangles[at] = mesh.triangles[t];
        order.meshTriangle[at] = std::uint32_t(t);
    }
    return order;
}

}  // namespace celray::raster
