#pragma once
// Private to tracer/embree: the bytes a render's own planes take beside the BVH (the colour
// framebuffer, the line pass's planes, a wide filter's supersampled plane, the render passes), so
// the memory limit refuses a frame before its planes are allocated, not at a GB-sized first touch.
#include <cstddef>

#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray {

// An upper bound on what rendering this scene's image allocates; withPasses: renderWithAovs,
// every pass counted whichever the scene lists.
std::size_t renderPlaneBytes(const Scene& scene, bool withPasses);

// What the line pass keeps of the meshes' topology once this scene's styles draw creases or
// contours (the adjacency and the joined edges, TraceScene::Impl::adjacency and joinedEdges):
// made on the first such render and kept with the traced scene.
std::size_t lineTopologyBytes(const Scene& scene);

// Throws Error("<scene source>: the scene needs about ... to trace (...), more than <limit>")
// when the traced geometry's estimate plus this render's planes is over the limit the scene was
// built under (BuildOptions::memoryLimit, CELRAY_MEMORY_LIMIT, the machine's memory).
void checkRenderMemory(const Scene& scene, const TraceScene& traced, bool withPasses);

}  // namespace celray
