#pragma once
// Private to tracer/embree: which objects are traced as instances of a shared mesh BVH and which
// are baked into the top-level BVH, and what memory that takes.
#include <cstddef>
#include <vector>

#include <celray/scene.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>
#include "toon/scene/memory_limit.hpp"

namespace celray {

struct GeometryPlan {
    // Per object: the index into `shared` of the mesh it instances, or -1 when it is baked.
    std::vector<int> sharedSlot;
    std::vector<const TriangleMesh*> shared;  // meshes with a BVH of their own, each once
    std::size_t bakedVertices = 0, bakedTriangles = 0;
    std::size_t sharedVertices = 0, sharedTriangles = 0;  // counted once per shared mesh
    std::size_t instances = 0;
};

// Auto instances a mesh once baking it would copy at least this many triangles beyond the first
// copy ((objects using it - 1) x its triangles). Baked, a build costs ~0.5 us a triangle on the
// 2-core machine; instanced, a 1080p frame traces ~0.1-0.3 s slower (two-level traversal, shadow
// rays one by one): the two meet near a quarter of a million copied triangles. Measurements in
// tracer/embree/bvh/geometry_plan.cpp.
constexpr std::size_t kInstanceFromCopiedTriangles = std::size_t(1) << 18;

GeometryPlan planGeometry(const Scene& scene, Instancing rule);

// The peak bytes building the plan's BVH and holding its objects is expected to take, and that
// with one frame's planes (renderPlaneBytes) and the line pass's mesh topology (lineTopologyBytes)
// as traceMemoryEstimate says.
std::size_t geometryBytes(const Scene& scene, const GeometryPlan& plan);
std::size_t estimateBytes(const Scene& scene, const GeometryPlan& plan);

// `limit` if nonzero, else CELRAY_MEMORY_LIMIT (Error if it is not a size), else availableMemory().
MemoryLimit resolveMemoryLimit(std::size_t limit);

// Throws Error("<scene source>: the scene needs about ...") when `need` is over the limit.
void checkMemory(const Scene& scene, const GeometryPlan& plan, std::size_t need, const MemoryLimit& have);

}  // namespace celray
