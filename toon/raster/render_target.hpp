#pragma once
// The framebuffer objects a raster frame draws into: RGBA8 colour with a 24-bit depth buffer
// (multisampled and resolved by a blit when the scene asks for anti-aliasing), or, for the
// comparison's probe pass, a float and an unsigned-integer target with the same depth buffer (the
// float one RGBA: RGB32F need not be renderable in OpenGL 3.3).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "toon/raster/gl_functions.hpp"
#include <celray/image_file.hpp>

namespace celray::raster {

class RenderTarget {
public:
    enum class Kind { Color, Probe };

    // Throws Error naming the GL call, or the framebuffer status, on failure.
    RenderTarget(const GlFunctions& gl, Kind kind, int width, int height, int samples = 1);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    // Binds the target and its viewport, and clears colour to (background, alpha) and depth to 1;
    // the probe's targets clear to zero, which reads as "no surface". Alpha output clears to
    // (0, 0, 0, 0): the resolved multisample colour is then premultiplied and its alpha the coverage.
    void begin(const glm::vec3& background, float alpha = 1.0f) const;

    // glReadPixels of the colour target as RGB (channels 3) or RGBA (4), top row first (OpenGL's
    // rows start at the bottom).
    Image8 readColor(int channels = 3) const;

    // The probe's two targets, top row first: (intensity, facing, depth, 0) and (object + 1, triangle + 1).
    void readProbe(std::vector<glm::vec4>& values, std::vector<glm::uvec2>& ids) const;

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }

private:
    void release();
    GLuint renderbuffer(GLenum format);
    void attach(GLuint framebuffer, GLenum attachment, GLuint buffer) const;
    void checkComplete(const char* what) const;

    const GlFunctions& gl_;
    Kind kind_;
    int width_, height_, samples_;
    GLuint framebuffer_ = 0, resolveFramebuffer_ = 0;
    std::vector<GLuint> renderbuffers_;
};

}  // namespace celray::raster
