#pragma once
// What a render produces: linear colour per pixel plus, for the comparison tools, the record of
// the sample nearest each pixel centre. Rows are stored top row first, as image files hold them.
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "toon/shading/toon_shading.hpp"

namespace celray {

constexpr std::uint32_t kNoHit = std::numeric_limits<std::uint32_t>::max();

struct PixelRecord {
    std::uint32_t object = kNoHit;     // index into Scene::objects
    std::uint32_t primitive = kNoHit;  // triangle index within the object's mesh
    float intensity = 0.0f;
    float facing = 0.0f;
    float intensityUnshadowed = 0.0f;  // what intensity would be without the shadow test
    ToonBand band = ToonBand::Low;
    bool silhouette = false;
    bool shadowed = false;
};

struct Framebuffer {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> color;       // linear; alpha is coverage
    std::vector<PixelRecord> records;   // empty unless requested

    Framebuffer() = default;
    Framebuffer(int w, int h, bool withRecords)
        : width(w), height(h), color(std::size_t(w) * std::size_t(h), glm::vec4(0.0f)),
          records(withRecords ? std::size_t(w) * std::size_t(h) : 0) {}

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
};

}  // namespace celray
