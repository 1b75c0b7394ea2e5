#pragma once
// Private to tracer/: what the tile kernel keeps of each sample for the render passes (AOVs), when
// a render asks for them (ShadingContext::aovs set; null, the kernel writes nothing and pays one
// untaken branch per packet). Every value is the one the colour image was shaded from, so the
// passes agree with the image by construction. Each sample is written by the one worker that
// traces its tile, into its own slot: no order of workers changes a byte.
#include <cstdint>
#include <vector>

#include "toon/base/default_init_allocator.hpp"

namespace celray {

// A record plane the kernel writes in full in a whole-frame render (every sample's ids, every
// centre's values; an interrupted render throws): allocated unwritten there, so its fresh pages
// are first touched by the tiles, in parallel, instead of by a fill beforehand. A windowed render
// fills it first (the pixels outside its window are background).
template <class T>
using RecordPlane = std::vector<T, DefaultInitAllocator<T>>;

struct AovSamples {
    int width = 0, height = 0, samples = 1;  // samples per axis, as ImageSettings::samples
    // Per pixel and sample, at [pixel * samples^2 + sy * samples + sx]: the object hit
    // (kNoHit: background) and its triangle. The triangles only where a pass needs them (the
    // material of an object with material slots); otherwise `primitive` is empty and not written.
    RecordPlane<std::uint32_t> object, primitive;
    // Per pixel, of the sample nearest the pixel centre (sx = sy = samples / 2, the one
    // PixelRecord keeps): view-space depth along the view axis, unit view-space normal, the toon
    // intensity after the shadow test, its band, and whether a shadow ray found the light blocked.
    std::vector<float> depth, normalX, normalY, normalZ, intensity;
    RecordPlane<std::uint8_t> band, shadowed;
    // Per pixel, of the centre sample: the share of its colour a mirror's or glass's bounces gave.
    // Empty (and not written) unless the pass is wanted and the scene has a mirror or a glass.
    std::vector<float> reflection;
    // Where the passes go only to files (AovRecords::AsFile), the normal and the intensity, which
    // the file holds as half, are kept as those halves (halfBits of the value) in the *Half planes
    // and the float planes stay empty: half the pages, and the file's bytes are the same.
    bool halfRecords = false;
    RecordPlane<std::uint16_t> normalXHalf, normalYHalf, normalZHalf, intensityHalf;

    // `whole`: the render traces every pixel (no window), so the record planes are left unwritten.
    void allocate(int w, int h, int s, bool withPrimitives, bool half, bool whole);
    std::size_t samplesPerPixel() const { return std::size_t(samples) * std::size_t(samples); }
};

}  // namespace celray
