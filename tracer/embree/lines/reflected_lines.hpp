#pragma once
// Private to tracer/embree: feature lines seen in mirrors and through glass
// (LineStyle::inReflections), by per-sample line attributes along the path (Ogaki and Georgiev,
// "Production ray tracing of feature lines", 2018).
//
// A second grid beside the line pass's own (feature_lines.hpp), of the same points: each point
// whose ray meets a mirror or a glass follows its path as the renderer's bounce rays do
// (secondary_rays.hpp: mirrored about the shading normal, through glass along the refracted
// branch, mirrored under total internal reflection, up to Scene::maxDepth surfaces) to the first
// surface that is neither, or the background. The point's surface is that end, and its path key
// names the mirrors and glasses passed, in order. Two neighbouring points are compared only when
// their keys agree (the same mirror, the same glass, the same way through); then exactly as the
// primary grid's points are (classify, bisection with rays that follow their paths too), so
// detection and coverage stay in image space: a reflected or refracted line has the asked width
// in the image, whatever the mirror's curvature or the glass's magnification. Its ink is weighted
// by the path's share (the mirror's value, or the glass's transmitted share, times the mean of the
// tint; a product over the path). The distance a depth test reads is the path's length, as the
// virtual image lies that far. Not in reflections: contour lines (mesh-edge contours projected
// from the camera) and the quick row test (both assume camera rays). The primary grid's lines,
// the mirror's own outline among them, are drawn after and over these.
#include <atomic>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene.hpp>
#include <celray/trace.hpp>
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/lines/line_grid.hpp"

namespace celray {

class LinePaths {
public:
    LinePaths(const Scene& scene, const TraceScene::Impl& traced, const LineFeatures& features);

    // Whether the scene has a mirror or a glass, a bounce budget, and a style that draws lines in
    // reflections: otherwise the pass has no second grid (and its image is the one without).
    bool any() const { return any_; }

    // Whether the surface of `hit` is a mirror or a glass.
    bool traced(const LineHit& hit) const;

    // The path of the camera ray through image point (px, py) past mirrors and glass: its end's
    // hit (t: the path's whole length) and `path` (key 0: the ray meets no mirror or glass first).
    // `primary`: that ray's hit, when the primary grid has it (then it is not traced again).
    // `rays`, when given, counts the rays traced.
    LineHit follow(double px, double py, LinePath& path, const LineHit* primary = nullptr, std::size_t* rays = nullptr) const;
    // The end's surface as the line tests read it; `key` the path's.
    LineSample trace(double px, double py, std::uint64_t& key, std::size_t* rays = nullptr) const;
    // The surface of a point of the second grid.
    LineSample sample(const LineHit& hit, const LinePath& path) const;

private:
    struct ObjectData {
        const TriangleMesh* mesh = nullptr;
        glm::dmat3 normalMatrix{1.0};
    };
    const Scene& scene_;
    const TraceScene::Impl& traced_;
    const LineFeatures& features_;
    std::vector<ObjectData> objects_;
    float epsilon_ = 0.0f;
    bool any_ = false;
};

// Traces the second grid: for each point of `primary` (its hits already there) on a mirror or a
// glass, its path; every other point gets key 0 and no hit. Adds the rays traced to `rays`.
void traceReflectedGrid(const LineGrid& primary, const LinePaths& paths, LineGrid& out, std::atomic<std::size_t>& rays,
                        const RenderOptions& options);

}  // namespace celray
