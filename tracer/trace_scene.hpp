#pragma once
// The Embree side of a scene: device, geometry and BVH. Embree's types stay inside tracer/; users
// see this handle only.
#include <cstddef>
#include <memory>
#include <string>

#include "tracer/scene/scene.hpp"

namespace celray {

enum class BuildQuality { Low, Medium, High };

struct BuildOptions {
    // Low: for a still the build dominates; medium/high trace ~10 % faster but build 2-3x longer
    // (numbers from `celray bench --explore` in README.md).
    BuildQuality quality = BuildQuality::Low;
    bool compact = false;  // RTC_SCENE_FLAG_COMPACT: less memory, slower traversal
    bool robust = true;    // RTC_SCENE_FLAG_ROBUST: watertight traversal, no rays slip between shared edges
    std::string deviceConfig;  // extra rtcNewDevice settings ("frequency_level=simd512", ...), for experiments
};

const char* buildQualityName(BuildQuality quality);

bool parseBuildQuality(const std::string& name, BuildQuality& out);

class TraceScene {
public:
    // Throws Error naming the Embree call and its error code on failure.
    TraceScene(const Scene& scene, const BuildOptions& options = {});
    ~TraceScene();
    TraceScene(const TraceScene&) = delete;
    TraceScene& operator=(const TraceScene&) = delete;

    double buildSeconds() const;
    // Bytes Embree holds for this scene (vertex copies and BVH) once built, and the most it held
    // at any moment of the build, as its memory monitor reports them.
    std::size_t embreeBytes() const;
    std::size_t embreePeakBytes() const;
    std::size_t triangleCount() const;
    float sceneScale() const;  // largest absolute world coordinate, for scale-aware ray offsets

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace celray
