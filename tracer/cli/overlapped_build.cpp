#include "tracer/cli/overlapped_build.hpp"

#include <chrono>

#include "toon/base/timing.hpp"

namespace celray::cli {

OverlappedBuild::~OverlappedBuild() {
    if (started_) group_.wait();  // the task keeps its error to itself: wait() does not throw
}

std::function<void(const Scene&)> OverlappedBuild::starter() {
    return [this](const Scene& scene) {
        if (started_) return;
        started_ = true;
        // The load goes on moving its scene and filling in the meshes' normals; the build reads
        // its own copy of the objects (the meshes themselves are shared, their geometry final).
        snapshot_ = std::make_shared<const Scene>(scene);
        group_.run([this] {
            try {
                built_ = std::make_unique<TraceScene>(*snapshot_, options_);
            } catch (...) {
                error_ = std::current_exception();
            }
        });
    };
}

std::unique_ptr<TraceScene> OverlappedBuild::take(const Scene& scene, double& waitedSeconds) {
    const auto start = std::chrono::steady_clock::now();
    if (!started_) {
        auto traced = std::make_unique<TraceScene>(scene, options_);
        waitedSeconds = secondsSince(start);
        return traced;
    }
    group_.wait();
    started_ = false;
    snapshot_.reset();
    waitedSeconds = secondsSince(start);
    if (error_) std::rethrow_exception(error_);
    return std::move(built_);
}

}  // namespace celray::cli
