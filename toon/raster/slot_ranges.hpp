#pragma once
// Private to toon/raster: a mesh's triangles grouped by material slot, so that each slot is one
// contiguous index range drawn with its own material uniforms.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh.hpp>

namespace celray::raster {

struct SlotRange {
    std::uint32_t slot = 0;
    std::uint32_t first = 0;  // first triangle of the range in the grouped order
    std::uint32_t count = 0;
};

struct SlotOrder {
    // Empty for a mesh without slots: its triangles are uploaded as they are, one range.
    std::vector<glm::uvec3> triangles;         // grouped by slot; within a slot in the mesh's order
    std::vector<std::uint32_t> meshTriangle;   // grouped position -> triangle index in the mesh
    std::vector<SlotRange> ranges;             // ascending slot, only the slots used
};

SlotOrder groupBySlot(const TriangleMesh& mesh);

}  // namespace celray::raster
