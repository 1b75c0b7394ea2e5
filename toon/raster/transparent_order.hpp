#pragma once
// The raster back end's semi-transparent triangles (material opacity < 1), in the order they are
// blended: back to front by the view-space depth of each triangle's centroid, across all objects,
// ties by object then triangle so the order (and the image) never depends on the sort. Drawn after
// every opaque triangle with the depth test on and depth writes off, each blended over what is
// there with its opacity (the over operator, as the tracer composites its layers front to back).
// Per triangle rather than per object, because the tracer's layers are per pixel: two panes of one
// mesh, or a closed semi-transparent object's front and back, then blend in their true order.
// What a per-triangle order still gets wrong is the class of triangles whose depth order changes
// across the pixels they share (triangles that intersect, or long ones whose centroids order them
// unlike their pixels): there the tracer's per-pixel order and this one differ. No GL here: the
// order is a CPU sort, tested alone.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene.hpp>

namespace celray::raster {

// One draw call of the blended pass: `count` triangles of object `object`'s slot `slot`, from
// triangle `first` of its mesh's sorted index list.
struct TransparentDraw {
    std::size_t object = 0;
    std::uint32_t slot = 0;
    std::size_t mesh = 0;  // index into the meshes the back end uploaded (meshOfObject)
    std::uint32_t first = 0, count = 0;
    float opacity = 1.0f;
};

struct TransparentOrder {
    // Per uploaded mesh, the vertex indices of its semi-transparent triangles in blending order
    // (a mesh drawn by several objects holds each object's triangles where they fall in the order).
    std::vector<std::vector<glm::uvec3>> meshTriangles;
    std::vector<TransparentDraw> draws;  // back to front
    bool empty() const { return draws.empty(); }
};

// Whether any object of the scene has a semi-transparent material.
bool hasTransparency(const Scene& scene);

// meshOfObject[i]: the uploaded mesh object i draws; meshCount: how many were uploaded.
TransparentOrder sortTransparentTriangles(const Scene& scene, const glm::mat4& view, const std::vector<std::size_t>& meshOfObject,
                                          std::size_t meshCount);

}  // namespace celray::raster
