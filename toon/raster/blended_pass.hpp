#pragma once
// The raster back end's blended pass: the semi-transparent triangles in the order of
// transparent_order.hpp, each blended over what is drawn with its opacity as the constant blend
// alpha (so any fragment shader, the seed's included, blends without writing an alpha of its own),
// depth tested but not written. Private to toon/raster.
#include <functional>
#include <vector>

#include "toon/raster/gl_functions.hpp"
#include "toon/raster/transparent_order.hpp"

namespace celray::raster {

// buffers: per mesh, the element buffer holding its sorted triangles (made on first use, kept
// for the next frame; the caller deletes them). draw(d, buffer) issues one draw call with the
// blend state set; restore() runs once after the last, with blending off and depth writes back on.
void drawBlendedPass(const GlFunctions& gl, const TransparentOrder& order, std::vector<GLuint>& buffers,
                     const std::function<void(const TransparentDraw&, GLuint)>& draw, const std::function<void()>& restore);

}  // namespace celray::raster
