#pragma once
// Private to tracer/embree: reconstruction filters wider than a pixel (image.filter, --filter).
//
// The box filter of one pixel (the seed's) is the mean of the pixel's own samples, summed in the
// tile kernel's accumulator. A wider filter needs the samples of the neighbouring pixels, which
// other tiles, on other threads, trace. So with such a filter the tile kernel also stores every
// sample in a supersampled plane (SampleBuffer), and once every tile is done a separable pass
// turns that plane into pixels: each row of samples filtered horizontally, then each column of
// those vertically. Every output value is one thread's fixed-order sum, so the image is the same
// for any thread count; with the box filter none of this exists (no plane, no pass).
#include <vector>

#include <celray/trace.hpp>

#include <glm/glm.hpp>

#include <celray/image_output.hpp>
#include "toon/image/framebuffer.hpp"

namespace celray {

// Every sample of the image, (width * samples) x (height * samples), sample (sx, sy) of pixel
// (x, y) at (x * samples + sx, y * samples + sy): where the stratified ray of that sample went.
struct SampleBuffer {
    int width = 0, height = 0;  // in samples
    int samples = 1;
    std::vector<glm::vec4> values;

    glm::vec4& at(int x, int y) { return values[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Sizes the plane for the image (every value is written by the tile kernel before it is read).
void allocateSamples(SampleBuffer& buffer, int width, int height, int samples);

// Overwrites every pixel of `out` (colour and alpha) with the filtered samples. The weights are
// normalised per pixel over the samples inside the image, so a flat frame stays flat up to its
// edges. Runs in the caller's task arena.
// With a window (RenderOptions::window), only the window's pixels are resolved, each exactly as
// in the whole image; the others are left as they are.
void resolveFilter(const PixelFilter& filter, const SampleBuffer& buffer, Framebuffer& out, const PixelWindow& window = {});

}  // namespace celray
