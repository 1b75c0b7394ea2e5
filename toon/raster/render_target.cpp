#include "toon/raster/render_target.hpp"

#include <cstdio>
#include <cstring>
#include <string>

#include <celray/error.hpp>

namespace celray::raster {

namespace {

const char* framebufferStatusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
        default: return "unknown framebuffer status";
    }
}

// OpenGL's row 0 is the bottom of the image; celray's images start with the top row.
template <typename T>
void copyFlipped(const std::vector<T>& bottomFirst, std::vector<T>& topFirst, int width, int height) {
    topFirst.resize(bottomFirst.size());
    const std::size_t row = std::size_t(width);
    for (int y = 0; y < height; ++y)
        std::memcpy(&topFirst[std::size_t(y) * row], &bottomFirst[std::size_t(height - 1 - y) * row], row * sizeof(T));
}

}  // namespace

RenderTarget::RenderTarget(const GlFunctions& gl, Kind kind, int width, int height, int samples)
    : gl_(gl), kind_(kind), width_(width), height_(height), samples_(kind == Kind::Probe ? 1 : samples) {
    try {
        GLint maxSize = 0, maxViewport[2] = {0, 0}, maxSamples = 0;
        gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
        gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
        gl_.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        gl_.check("glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE)");
        const int limit = std::min(maxSize, std::min(maxViewport[0], maxViewport[1]));
        if (width > limit || height > limit)
            throw Error("opengl: a " + std::to_string(width) + "x" + std::to_string(height) +
                        " framebuffer is larger than this driver's limit of " + std::to_string(limit) + " pixels a side");
        if (samples_ > maxSamples) samples_ = maxSamples;

        gl_.GenFramebuffers(1, &framebuffer_);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        gl_.check("glBindFramebuffer");
        if (kind == Kind::Color) {
            attach(framebuffer_, GL_COLOR_ATTACHMENT0, renderbuffer(GL_RGBA8));
            attach(framebuffer_, GL_DEPTH_ATTACHMENT, renderbuffer(GL_DEPTH_COMPONENT24));
            checkComplete("RGBA8 + DEPTH_COMPONENT24");
            if (samples_ > 1) {
                // The multisampled buffers are drawn into; this single-sampled one is read.
                const int drawSamples = samples_;
                samples_ = 1;
                gl_.GenFramebuffers(1, &resolveFramebuffer_);
                gl_.BindFramebuffer(GL_FRAMEBUFFER, resolveFramebuffer_);
                attach(resolveFramebuffer_, GL_COLOR_ATTACHMENT0, renderbuffer(GL_RGBA8));
                checkComplete("RGBA8 resolve");
                samples_ = drawSamples;
            }
        } else {
            attach(framebuffer_, GL_COLOR_ATTACHMENT0, renderbuffer(GL_RGBA32F));
            attach(framebuffer_, GL_COLOR_ATTACHMENT1, renderbuffer(GL_RG32UI));
            attach(framebuffer_, GL_DEPTH_ATTACHMENT, renderbuffer(GL_DEPTH_COMPONENT24));
            const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
            gl_.DrawBuffers(2, buffers);
            gl_.check("glDrawBuffers");
            checkComplete("probe RGBA32F + RG32UI + DEPTH_COMPONENT24");
        }
    } catch (...) {
        release();
        throw;
    }
}

RenderTarget::~RenderTarget() { release(); }

void RenderTarget::release() {
    if (framebuffer_) gl_.DeleteFramebuffers(1, &framebuffer_);
    if (resolveFramebuffer_) gl_.DeleteFramebuffers(1, &resolveFramebuffer_);
    if (!renderbuffers_.empty()) gl_.DeleteRenderbuffers(GLsizei(renderbuffers_.size()), renderbuffers_.data());
    framebuffer_ = resolveFramebuffer_ = 0;
    renderbuffers_.clear();
}

GLuint RenderTarget::renderbuffer(GLenum format) {
    GLuint buffer = 0;
    gl_.GenRenderbuffers(1, &buffer);
    renderbuffers_.push_back(buffer);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, buffer);
    if (samples_ > 1)
        gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, format, width_, height_);
    else
        gl_.RenderbufferStorage(GL_RENDERBUFFER, format, width_, height_);
    gl_.check(samples_ > 1 ? "glRenderbufferStorageMultisample" : "glRenderbufferStorage");
    return buffer;
}

void RenderTarget::attach(GLuint framebuffer, GLenum attachment, GLuint buffer) const {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
    gl_.check("glFramebufferRenderbuffer");
}

void RenderTarget::checkComplete(const char* what) const {
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return;
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", unsigned(status));
    throw Error(std::string("opengl: glCheckFramebufferStatus(") + what + "): " + framebufferStatusName(status) + " (" + hex + ")");
}

void RenderTarget::begin(const glm::vec3& background, float alpha) const {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.Viewport(0, 0, width_, height_);
    if (kind_ == Kind::Color) {
        gl_.ClearColor(background.r, background.g, background.b, alpha);
        gl_.ClearDepth(1.0);
        gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    } else {
        const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        const GLuint none[4] = {0, 0, 0, 0};
        const GLfloat far = 1.0f;
        gl_.ClearBufferfv(GL_COLOR, 0, zero);
        gl_.ClearBufferuiv(GL_COLOR, 1, none);
        gl_.ClearBufferfv(GL_DEPTH, 0, &far);
    }
    gl_.check("glClear");
}

Image8 RenderTarget::readColor(int channels) const {
    GLuint source = framebuffer_;
    if (resolveFramebuffer_) {
        gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFramebuffer_);
        gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        gl_.check("glBlitFramebuffer (multisample resolve)");
        source = resolveFramebuffer_;
    }
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, source);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<glm::u8vec4> bottomFirst(std::size_t(width_) * std::size_t(height_));
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomFirst.data());
    gl_.check("glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE)");

    Image8 image;
    image.width = width_;
    image.height = height_;
    const std::size_t n = std::size_t(channels);
    image.channels = channels;
    image.pixels.resize(bottomFirst.size() * n);
    for (int y = 0; y < height_; ++y) {
        const glm::u8vec4* row = &bottomFirst[std::size_t(height_ - 1 - y) * std::size_t(width_)];
        std::uint8_t* out = &image.pixels[std::size_t(y) * std::size_t(width_) * n];
        for (int x = 0; x < width_; ++x)
            for (std::size_t c = 0; c < n; ++c) out[n * std::size_t(x) + c] = row[x][int(c)];
    }
    return image;
}

void RenderTarget::readProbe(std::vector<glm::vec4>& values, std::vector<glm::uvec2>& ids) const {
    const std::size_t count = std::size_t(width_) * std::size_t(height_);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
    std::vector<glm::vec4> floatRows(count);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, floatRows.data());
    gl_.check("glReadPixels(GL_RGBA, GL_FLOAT)");
    std::vector<glm::uvec2> idRows(count);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl_.ReadPixels(0, 0, width_, height_, GL_RG_INTEGER, GL_UNSIGNED_INT, idRows.data());
    gl_.check("glReadPixels(GL_RG_INTEGER, GL_UNSIGNED_INT)");
    copyFlipped(floatRows, values, width_, height_);
    copyFlipped(idRows, ids, width_, height_);
}

}  // namespace celray::raster
