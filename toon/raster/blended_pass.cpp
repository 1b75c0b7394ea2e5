#include "toon/raster/blended_pass.hpp"

namespace celray::raster {

void drawBlendedPass(const GlFunctions& gl, const TransparentOrder& order, std::vector<GLuint>& buffers,
                     const std::function<void(const TransparentDraw&, GLuint)>& draw, const std::function<void()>& restore) {
    if (order.empty()) return;
    buffers.resize(order.meshTriangles.size(), 0);
    for (std::size_t m = 0; m < order.meshTriangles.size(); ++m) {
        const std::vector<glm::uvec3>& list = order.meshTriangles[m];
        if (list.empty()) continue;
        if (!buffers[m]) gl.GenBuffers(1, &buffers[m]);
        // Through the array target, as the mesh upload does: no vertex array's element binding changes.
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers[m]);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(list.size() * sizeof(glm::uvec3)), list.data(), GL_STREAM_DRAW);
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl.check("glBufferData (the blended pass's triangles)");
    gl.Enable(GL_BLEND);
    // colour = a * fragment + (1 - a) * colour, alpha = a * 1 + (1 - a) * alpha: the over operator
    // on premultiplied colour, back to front.
    gl.BlendFuncSeparate(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    gl.DepthMask(GL_FALSE);
    gl.check("glBlendFuncSeparate");
    for (const TransparentDraw& d : order.draws) {
        gl.BlendColor(0.0f, 0.0f, 0.0f, d.opacity);
        draw(d, buffers[d.mesh]);
    }
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    restore();
    gl.check("the blended pass");
}

}  // namespace celray::raster
