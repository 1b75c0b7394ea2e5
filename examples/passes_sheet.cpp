// Reads the render passes of one frame (the multi-layer EXR that `celray render --aov FILE.exr`
// writes) through the public API and lays every pass out as a picture, the way a compositor shows
// them: one tile per pass, left to right and top to bottom in the order of kAovPassNames, after the
// colour (over a checkerboard, so coverage alpha shows) and the alpha itself.
//
//     passes_sheet PASSES.exr SHEET.png [COLUMNS]
//
// It is how scenes/images/passes.png is made (tests/golden/output_pictures.py), and a small
// example of reading the passes back: channel names as OpenEXR writes them ("N.X", "CryptoObject00.R"),
// a Cryptomatte's ids as floats whose bits name the object.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <celray/aov_passes.hpp>
#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>

namespace {

using Shade = std::function<glm::vec3(std::size_t pixel)>;

// A colour per id that neighbouring ids do not share (a 32-bit integer hash spread over RGB), for
// the objectId / materialId passes and the Cryptomatte preview.
glm::vec3 idColor(std::uint32_t id) {
    id ^= id >> 16;
    id *= 0x7feb352dU;
    id ^= id >> 15;
    id *= 0x846ca68bU;
    id ^= id >> 16;
    return glm::vec3(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u)) / 255.0f * 0.8f + 0.2f;
}

const std::vector<float>& plane(const celray::ChannelImage& passes, const std::string& name) {
    const std::vector<float>* found = passes.find(name);
    if (!found) throw celray::Error("passes file has no channel " + name);
    return *found;
}

struct Tile {
    std::string pass;
    Shade shade;
};

// The tiles for the passes the file holds (a file holds only the passes the scene asked for).
std::vector<Tile> tilesOf(const celray::ChannelImage& passes) {
    const int width = passes.width;
    const auto& r = plane(passes, "R");
    const auto& g = plane(passes, "G");
    const auto& b = plane(passes, "B");
    const auto& a = plane(passes, "A");
    std::vector<Tile> tiles;
    // Colour is premultiplied in an EXR: over a checkerboard it is colour + (1 - alpha) * board.
    tiles.push_back({"RGBA", [&, width](std::size_t p) {
                         const int x = int(p % std::size_t(width)), y = int(p / std::size_t(width));
                         const float board = ((x / 12 + y / 12) % 2) ? 0.8f : 0.55f;
                         return glm::vec3(r[p], g[p], b[p]) + (1.0f - a[p]) * board;
                     }});
    tiles.push_back({"A", [&](std::size_t p) { return glm::vec3(a[p]); }});
    for (const char* name : celray::kAovPassNames) {
        const std::string pass = name;
        if (pass == "Z" && passes.find("Z")) {
            // Near white, far dark, over the depth range of the covered pixels; the background black.
            const auto& z = plane(passes, "Z");
            float nearest = INFINITY, farthest = -INFINITY;
            for (float v : z)
                if (std::isfinite(v)) nearest = std::min(nearest, v), farthest = std::max(farthest, v);
            const float range = farthest > nearest ? farthest - nearest : 1.0f;
            tiles.push_back({pass, [&z, nearest, range](std::size_t p) {
                                 return std::isfinite(z[p]) ? glm::vec3(1.0f - 0.85f * (z[p] - nearest) / range) : glm::vec3(0.0f);
                             }});
        } else if (pass == "N" && passes.find("N.X")) {
            const auto& x = plane(passes, "N.X");
            const auto& y = plane(passes, "N.Y");
            const auto& zc = plane(passes, "N.Z");
            tiles.push_back({pass, [&](std::size_t p) {
                                 const glm::vec3 n(x[p], y[p], zc[p]);
                                 return n == glm::vec3(0.0f) ? n : 0.5f + 0.5f * n;
                             }});
        } else if ((pass == "intensity" || pass == "shadow") && passes.find(pass)) {
            const auto& v = plane(passes, pass);
            tiles.push_back({pass, [&v](std::size_t p) { return glm::vec3(v[p]); }});
        } else if (pass == "band" && passes.find("band")) {
            const auto& v = plane(passes, "band");
            tiles.push_back({pass, [&v, &a](std::size_t p) { return a[p] > 0.0f ? glm::vec3(0.25f + 0.375f * v[p]) : glm::vec3(0.0f); }});
        } else if (pass == "line" && passes.find("line")) {
            // Dark lines on white, as they print.
            const auto& v = plane(passes, "line");
            tiles.push_back({pass, [&v](std::size_t p) { return glm::vec3(1.0f - v[p]); }});
        } else if ((pass == "objectId" || pass == "materialId") && passes.find(pass)) {
            const auto& v = plane(passes, pass);
            tiles.push_back({pass, [&v](std::size_t p) { return v[p] < 0.0f ? glm::vec3(0.0f) : idColor(std::uint32_t(v[p]) + 1u); }});
        } else if ((pass == "CryptoObject" || pass == "CryptoMaterial") && passes.find(pass + "00.R")) {
            // The preview Cryptomatte viewers show: the first rank's id as a colour, times its coverage.
            const auto& id = plane(passes, pass + "00.R");
            const auto& coverage = plane(passes, pass + "00.G");
            tiles.push_back({pass, [&id, &coverage](std::size_t p) {
                                 std::uint32_t bits;
                                 std::memcpy(&bits, &id[p], sizeof bits);
                                 return bits == 0 ? glm::vec3(0.0f) : idColor(bits) * coverage[p];
                             }});
        }
    }
    return tiles;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 && argc != 4) {
        std::fprintf(stderr, "usage: %s PASSES.exr SHEET.png [COLUMNS]\n", argv[0]);
        return 2;
    }
    try {
        const celray::ChannelImage passes = celray::readChannelImage(argv[1]);
        const std::vector<Tile> tiles = tilesOf(passes);
        const int columns = argc == 4 ? std::max(1, std::atoi(argv[3])) : 4;
        const int rows = (int(tiles.size()) + columns - 1) / columns;
        const int gap = 4, w = passes.width, h = passes.height;
        celray::Image sheet(columns * w + (columns - 1) * gap, rows * h + (rows - 1) * gap);
        std::fill(sheet.color.begin(), sheet.color.end(), glm::vec4(1.0f));
        for (std::size_t t = 0; t < tiles.size(); ++t) {
            const int left = int(t % std::size_t(columns)) * (w + gap), top = int(t / std::size_t(columns)) * (h + gap);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    sheet.at(left + x, top + y) = glm::vec4(tiles[t].shade(std::size_t(y) * std::size_t(w) + std::size_t(x)), 1.0f);
        }
        celray::writeImage(sheet, argv[2]);
        for (std::size_t t = 0; t < tiles.size(); ++t) std::printf("%s%s", t ? " " : "", tiles[t].pass.c_str());
        std::printf("\n");
    } catch (const celray::Error& e) {
        std::fprintf(stderr, "passes_sheet: %s\n", e.what());
        return 1;
    }
    return 0;
}
