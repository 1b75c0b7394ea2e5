#pragma once
// Inside the image module: every pixel read through OpenImageIO's ImageInput. The header's claim is
// checked first (image_limits.hpp), then the pixels are read a block of rows at a time into a buffer
// that grows with them, so a file that claims more than it holds fails at its first missing block
// with the memory its real rows took, not with the claimed image allocated and zero-filled.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "toon/image/image_limits.hpp"

namespace celray {

// Empty when the opened image's claim is one celray reads from `fileBytes` of file; otherwise why not.
inline std::string claimProblem(const OIIO::ImageInput& in, std::uint64_t fileBytes) {
    const OIIO::ImageSpec& spec = in.spec();
    std::string problem = claimedSizeProblem(spec.width, spec.height);
    if (problem.empty() && (spec.depth > 1 || spec.nchannels <= 0))
        problem = "a volume image or one without channels, not a picture celray reads";
    // A palette PNG reads as RGB(A) but may store one bit a pixel: the least any PNG stores.
    if (problem.empty() && std::string(in.format_name()) == "png") problem = pngContentProblem(spec.width, spec.height, 1, fileBytes);
    return problem;
}

// Reads subimage 0, level 0, every channel, as T (std::uint8_t or float), rows top first, into
// `out`. Empty on success; otherwise OpenImageIO's reason (or a plain one when it gives none).
template <typename T>
std::string readPixelsGrowing(OIIO::ImageInput& in, std::vector<T>& out) {
    const OIIO::ImageSpec& spec = in.spec();
    const OIIO::TypeDesc type = OIIO::BaseTypeFromC<T>::value;
    const std::size_t rowValues = std::size_t(spec.width) * std::size_t(spec.nchannels);
    // About 16 MiB a block, in whole tiles for a tiled file.
    int block = std::max(1, int((std::size_t(16) << 20) / std::max<std::size_t>(1, rowValues * sizeof(T))));
    if (spec.tile_width > 0) {
        const int tile = std::max(1, spec.tile_height);
        block = std::max(tile, block / tile * tile);
    }
    out.clear();
    for (int y = 0; y < spec.height; y += block) {
        const int rows = std::min(block, spec.height - y);
        out.resize(std::size_t(y + rows) * rowValues);
        T* at = out.data() + std::size_t(y) * rowValues;
        const bool ok = spec.tile_width > 0
                            ? in.read_tiles(0, 0, spec.x, spec.x + spec.width, spec.y + y, spec.y + y + rows, spec.z, spec.z + 1, 0,
                                            spec.nchannels, type, at)
                            : in.read_scanlines(0, 0, spec.y + y, spec.y + y + rows, spec.z, 0, spec.nchannels, type, at);
        if (!ok) {
            out.clear();
            const std::string reason = in.geterror();
            return reason.substr(0, reason.find('\n')).empty() ? std::string("the file ends early or is corrupt")
                                                               : reason.substr(0, reason.find('\n'));
        }
    }
    return {};
}

}  // namespace celray
