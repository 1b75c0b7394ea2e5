#pragma once
// The traced back end: an Embree scene built once from a Scene, and renders of it. Primary rays in
// 16-wide packets over 8x8 tiles, the toon shading per hit, optional shadow rays. Every pixel
// depends only on its own rays, so the image is identical for any thread count and tile order.
//
//     celray::Image image = celray::render(scene);          // builds the BVH, traces, returns the image
//
//     celray::TraceScene traced(scene);                      // or keep the BVH for several frames
//     for (...) { scene.camera = ...; celray::Image frame = celray::render(scene, traced); }
//
//     scene.objects[2].model = ...;                          // objects moved: refit, not rebuilt
//     traced.update(scene);
//
// What the scene asks for (shadows, samples, size, toon model) comes from the Scene alone;
// RenderOptions only say how to run (threads, progress, cancel).
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include <celray/image.hpp>
#include <celray/scene.hpp>

namespace celray {

enum class BuildQuality { Low, Medium, High };

// How objects that share a mesh (the same SceneObject::mesh) go into the BVH. Auto: each such mesh
// gets one BVH of its own and every object an instance of it (one copy of the mesh however many
// objects use it) once enough objects share it for that to pay; objects below that are baked into
// the top-level BVH in world space, which traces faster. Never/Always force one way (tests, bench).
enum class Instancing { Auto, Never, Always };

struct BuildOptions {
    // Low: for a still the build dominates; medium/high trace ~10 % faster but build 2-3x longer
    // (numbers from `celray bench --explore` in tracer/bench/README.md).
    BuildQuality quality = BuildQuality::Low;
    bool compact = false;  // less memory, slower traversal
    bool robust = true;    // watertight traversal: no ray slips between triangles sharing an edge
    const std::atomic<bool>* cancel = nullptr;  // when it turns true the build stops and throws Error
    Instancing instancing = Instancing::Auto;
    // The most memory the build may expect to need (traceMemoryEstimate): 0 takes the environment
    // variable CELRAY_MEMORY_LIMIT (bytes, or with a K/M/G/T suffix) if set, else all the memory
    // celray may use (the machine's, ulimit -v, the control group's limit).
    std::size_t memoryLimit = 0;
};

// What TraceScene::update did.
enum class TraceUpdate {
    Kept,     // the same objects, meshes and models: nothing to do
    Refit,    // only models changed: the moved objects' instance transforms set, or their world-space
              // vertices re-copied, and the top-level BVH recommitted over the same geometries
    Rebuilt,  // objects added or removed, another mesh, or a mesh whose numbers changed: a new build
};

// The Embree side of a scene: device, geometry and BVH. It keeps pointers to the scene's meshes
// (and copies their positions), so the meshes must outlive it; the camera, light, material and toon
// settings are read at each render, so one TraceScene serves any number of frames of the same
// geometry. Objects that move are brought up to date by update().
class TraceScene {
public:
    // Throws Error naming the Embree call and its error code on failure, and Error("<source>: the
    // scene needs about ... to trace ...") before building anything when its estimate is over the
    // memory limit (BuildOptions::memoryLimit). The scene must be valid (validateScene).
    explicit TraceScene(const Scene& scene, const BuildOptions& options = {});
    ~TraceScene();
    TraceScene(const TraceScene&) = delete;
    TraceScene& operator=(const TraceScene&) = delete;

    // Brings the BVH to `scene`'s objects; afterwards it renders exactly what a TraceScene built
    // fresh from `scene` with the same BuildOptions renders, bit for bit. Detected, per object:
    // its model (compared exactly) and its mesh (the same TriangleMesh object, the same vertex and
    // triangle counts, the triangle array where it was, and a hash of positions and triangles, so
    // a mesh edited in place is seen; ~5 ms per 1M triangles). Models alone changed: an instanced
    // object gets its new transform; a baked one (Instancing::Auto bakes a mesh used once) has its
    // world-space vertices re-copied into Embree's buffer; then the top-level BVH is recommitted
    // over the same geometries, which for baked triangles costs about what their build cost (the
    // device, geometries and buffers are kept). For objects that move every frame, build with
    // Instancing::Always: a move then costs only the top level over the instances (milliseconds).
    // Anything else changed: rebuilt from `scene`, the old BVH kept until the new one is built.
    // `cancel` stops the recommit or rebuild (Error "render interrupted"; the next update rebuilds).
    // Not while a render of this TraceScene runs on another thread (renders may share it; an update
    // needs it alone: the Python binding holds a reader-writer lock for that).
    TraceUpdate update(const Scene& scene, const std::atomic<bool>* cancel = nullptr);

    // Whether this TraceScene traces `scene`'s objects as they are now: the same number, each with
    // the mesh object and model it was built or last updated with (no hash: the meshes' numbers are
    // not compared). Rendering a scene that does not match draws its objects where they were.
    bool matches(const Scene& scene) const;

    double buildSeconds() const;
    // Bytes Embree holds for this scene (vertex copies and BVH) once built, and the most it held
    // at any moment of the build, as its memory monitor reports them.
    std::size_t embreeBytes() const;
    std::size_t embreePeakBytes() const;
    std::size_t triangleCount() const;     // as traced: every object's triangles, instanced or not
    std::size_t instanceCount() const;     // objects traced as instances of a shared mesh BVH
    std::size_t estimatedBytes() const;    // what traceMemoryEstimate said before the build
    float sceneScale() const;  // largest absolute world coordinate, for scale-aware ray offsets

    struct Impl;

private:
    friend struct TraceSceneAccess;  // the tracer's own code (tracer/embree/bvh/embree_impl.hpp)
    std::unique_ptr<Impl> impl_;
};

// Bytes a TraceScene of this scene (with these options' instancing rule) and its framebuffer are
// expected to need at their peak: Embree's vertex copies and BVH nodes per triangle, one record per
// instance, the per-object shading tables, the framebuffer and, where the lines draw creases or
// contours, the topology kept for each such mesh.
std::size_t traceMemoryEstimate(const Scene& scene, const BuildOptions& options = {});

// A rectangle of the image's pixels, [x0, x1) x [y0, y1), top row 0. Empty: the whole image.
struct PixelWindow {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
};

struct RenderOptions {
    int threads = 0;            // 0: all cores
    // Only these pixels are wanted (a tile of a farm render): the render traces them and a guard
    // band around them wide enough for all that reads neighbouring pixels (renderGuard), so the
    // window's pixels equal the whole render's bit for bit; the image keeps its full size and
    // the pixels beyond the band are left unrendered (of no meaning). Empty: every pixel.
    PixelWindow window;
    bool clampSamples = true;   // clamp each sample to [0,1] before averaging (8-bit outputs); off for EXR
    std::function<void(double)> progress;       // fraction done, called from worker threads, serialised
    const std::atomic<bool>* cancel = nullptr;  // when it turns true the render stops and throws Error
};

struct RenderStats {
    double seconds = 0.0;
    std::size_t primaryRays = 0;
    std::size_t shadowRays = 0;
    std::size_t lineRays = 0;   // the feature-line pass's grid and bisection rays
    std::size_t secondaryRays = 0;  // mirror and glass bounces (Material::mirror, Material::glass)
    double lineSeconds = 0.0;   // of seconds, the feature-line pass
};

// The guard band a windowed render traces around its window, in pixels: the pixel filter's
// reach, and the feature lines' (half their widest width, the grid's cells, and the strokes'
// taper and minLength, which are measured along a stroke).
int renderGuard(const Scene& scene);

// The window grown by renderGuard and kept within the image: the pixels a windowed render traces.
PixelWindow guardedWindow(const Scene& scene, const PixelWindow& window);

// Validates the scene, builds its TraceScene and renders it. Throws Error("render interrupted")
// if cancelled, Error("<source>: ...") for an invalid scene.
Image render(const Scene& scene, const RenderOptions& options = {});

// Renders with a TraceScene built from this scene's geometry.
Image render(const Scene& scene, const TraceScene& traced, const RenderOptions& options = {},
             RenderStats* stats = nullptr);

}  // namespace celray
