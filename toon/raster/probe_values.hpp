#pragma once
// Private to toon/raster: the probe pass's render target, read back, as a RasterProbe. The target
// holds (intensity, facing, depth) and (object + 1, primitive + 1) per pixel, 0 for background,
// and the primitive is the uploaded index buffer's triangle: a mesh with material slots is
// uploaded grouped by slot, so its numbers go back to the mesh's through meshTriangle.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "toon/image/framebuffer.hpp"
#include "toon/raster/raster_renderer.hpp"

namespace celray::raster {

// meshTriangle(object): the uploaded-to-mesh triangle table of that object's mesh (null or empty:
// the same numbers).
RasterProbe probeFromTarget(const std::vector<glm::vec4>& values, const std::vector<glm::uvec2>& ids, int width, int height,
                            const std::function<const std::vector<std::uint32_t>*(std::uint32_t object)>& meshTriangle);

}  // namespace celray::raster
