#pragma once
// Why a raster pixel and a traced pixel differ. Every pixel gets exactly one class; the first rule
// that applies wins, in this order:
//
//   identical            all three 8-bit channels equal
//   rounding             no channel differs by more than the tolerance (1/255 by default): the two
//                        back ends' float arithmetic differs in the last bits (llvmpipe's varying
//                        interpolation vs the tracer's hit point) and the 8-bit rounding falls apart
//   coverage edge        the two images see a different surface at this pixel, and it is an edge
//                        that moved by less than a pixel: for another object (or background), each
//                        side's object is within the other image's 3x3 neighbourhood; for another
//                        triangle of the same object, the two triangles share a corner (or, as for
//                        objects, each is within the other image's 3x3 neighbourhood)
//   shadow               the tracer's shadow rays are on and found this point's light blocked; the
//                        seed's raster program casts no shadows
//   silhouette boundary  |N.V - silhouetteThreshold| <= e_s in either back end
//   band boundary        |intensity - bandThreshold| or |intensity - highlightThreshold| <= e_b in
//                        either back end
//   where e = epsilon + half the value's largest change to a 4-neighbour on the same object in the
//   traced image: where the value changes fast (near the silhouette, on coarse meshes) a threshold
//   half a pixel away is still the same boundary, shifted by sub-pixel differences in sampling
//   unexplained          none of the above: a real disagreement
#include <array>
#include <cstdint>

namespace celray::compare {

enum class PixelClass : std::uint8_t {
    Identical,
    Rounding,
    CoverageEdge,
    Shadow,
    SilhouetteBoundary,
    BandBoundary,
    Unexplained,
};

constexpr int kPixelClassCount = 7;

struct PixelClassInfo {
    const char* key;          // report.json key
    const char* label;        // report.html legend
    const char* description;
    std::array<std::uint8_t, 3> color;  // diff.png colour; identical pixels are the dimmed trace instead
};

const PixelClassInfo& pixelClassInfo(PixelClass c);

// The default epsilons. On the bundled scenes llvmpipe and the tracer agree on intensity and N.V to
// 1e-5 or better at nearly every pixel where both see the same triangle, and to 5e-4 at worst
// (llvmpipe snaps vertices to 1/256 pixel, which moves interpolated normals where they vary fast);
// 1e-3 is above that and far below any threshold change a user would make.
constexpr float kDefaultBandEpsilon = 1e-3f;
constexpr float kDefaultSilhouetteEpsilon = 1e-3f;

}  // namespace celray::compare
