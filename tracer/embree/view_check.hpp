#pragma once
// What the camera sees, from a coarse grid of primary rays (about 64 x 36 over the image): how much
// of each object is covered, how much of that faces away from the eye (N.V < 0: a mesh wound
// inward, which the seed shader draws black) and how much is at the silhouette threshold (an
// edge-on view). A few thousand rays cost next to nothing beside a render, need no per-pixel
// records, and answer the same question for the raster version, which has no hit records at all.
#include <cstddef>
#include <vector>

#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray {

struct ViewCounts {
    std::size_t covered = 0;     // samples that hit
    std::size_t backFacing = 0;  // of those, N.V < 0 (N the shader's interpolated normal, V towards the eye)
    std::size_t silhouette = 0;  // of those, max(0, N.V) <= the silhouette threshold: drawn black
};

struct ViewSamples {
    std::size_t samples = 0;
    ViewCounts total;
    std::vector<ViewCounts> objects;  // one per Scene::objects
};

// About `rays` rays through the centres of a grid of cells over the image, its aspect kept. The
// TraceScene must have been built from this scene's geometry.
ViewSamples sampleView(const Scene& scene, const TraceScene& traced, int rays = 64 * 36);

}  // namespace celray
