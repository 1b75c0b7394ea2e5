#pragma once
// One bench case: a scene or mesh file taken through every stage of a still, each repeated and
// reduced to its median, plus the Embree limit for the same rays, thread scaling, a raster frame
// and the memory the process held.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "tracer/bench/raster_frame.hpp"
#include "tracer/bench/timing_summary.hpp"
#include <celray/trace.hpp>

namespace celray::bench {

struct BenchOptions {
    int width = 0, height = 0;  // when positive, replace the scene's image size
    int repeat = 5;             // timed frames per frame stage
    int setupRepeat = 3;        // loads and BVH builds
    int threads = 0;            // 0: all cores
    BuildOptions build;
    bool raster = true;
    bool recomputeNormals = false;  // ignore normals in the file (the loader computes them)
    bool weld = false;                 // MeshLoadOptions::weld
    std::optional<float> smoothAngle;  // MeshLoadOptions::smoothAngle
    // Called with a short description of the stage about to run ("bvh 2/3"), for a progress line.
    std::function<void(const std::string&)> progress;
};

struct BenchCase {
    std::string label;      // "1m", or the file name
    std::string source;
    std::size_t triangles = 0;
    int width = 0, height = 0;
    int threads = 0;        // what "all cores" was

    TimingSummary load, normals, bvh;     // as the loader and TraceScene report them
    double normalsComputed = 0.0;         // computeVertexNormals on the loaded mesh (what a file without normals costs)
    double topology = 0.0;                // the loader's topology summary alone
    TimingSummary single;                 // primary rays, one rtcIntersect1 each
    TimingSummary limit;                  // the same rays, rtcIntersect16 packets: the limit
    TimingSummary render;                 // celray's render(): framebuffer, trace, shade
    TimingSummary renderReused;           // renderInto() a kept framebuffer
    TimingSummary shadows;                // render() with shadow rays
    TimingSummary lines, linesCpu;        // render() with feature lines of every kind, 2 px wide
    TimingSummary general, generalCpu;    // render() with the "cel" preset's general model, lines off
    // A scene with textures, textured and with its textures taken away, at 1 and 3x3 samples
    // (invalid, printed "-", for a scene without textures).
    TimingSummary textured[2], untextured[2], texturedCpu[2], untexturedCpu[2];
    // The process's CPU time (all threads) for the same frames: on a machine others are using,
    // wall time includes waiting for a core, CPU time mostly does not.
    TimingSummary singleCpu, limitCpu, renderCpu, shadowsCpu;
    TimingSummary limitOne, limitTwo;     // the limit with one and two threads
    TimingSummary renderOne, renderTwo;   // render() with one and two threads
    // A frame and its files without and with the passes (passes_frame.hpp), wall and CPU time.
    TimingSummary plainFrame, passesFrame, plainFrameCpu, passesFrameCpu;
    std::size_t primaryRays = 0, shadowRays = 0, lineRays = 0;
    RasterTiming raster;

    std::size_t meshBytes = 0;       // positions, normals and indices of every distinct mesh
    std::size_t meshFileBytes = 0;   // the files those meshes were read from
    std::size_t embreeBytes = 0;     // what Embree holds once built: vertex copies and BVH
    std::size_t embreePeakBytes = 0; // the most Embree held during the build
    std::size_t baselineBytes = 0;   // resident before loading
    std::size_t setupPeakBytes = 0;  // peak resident through the first load and build
    std::size_t peakBytes = 0;       // peak resident through the whole case
};

// Throws Error for a file the loader or Embree rejects.
BenchCase runBenchCase(const std::string& path, const std::string& label, const BenchOptions& options);

}  // namespace celray::bench
