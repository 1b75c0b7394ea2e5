#pragma once
// The BVH built beside the end of the scene load. The load calls back once the meshes' positions
// and triangles are final (SceneLoadOptions::onGeometryReady); the build then starts as a TBB
// task from a copy of the scene, while the load makes the normals, the topology summaries and a
// bare mesh's framing. The BVH depends on nothing those write, so it is the one built after the
// load, and the image the same.
#include <exception>
#include <functional>
#include <memory>

#include <tbb/task_group.h>

#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray::cli {

class OverlappedBuild {
public:
    explicit OverlappedBuild(const BuildOptions& options) : options_(options) {}
    ~OverlappedBuild();  // waits for a build still running (the load failed after starting it)
    OverlappedBuild(const OverlappedBuild&) = delete;
    OverlappedBuild& operator=(const OverlappedBuild&) = delete;

    // For SceneLoadOptions::onGeometryReady: starts the build.
    std::function<void(const Scene&)> starter();

    // The BVH of `scene`: the one started during the load, or built now where the load did not
    // call back (a glTF scene). Rethrows the build's error. `waitedSeconds` gets how long the
    // caller waited for it.
    std::unique_ptr<TraceScene> take(const Scene& scene, double& waitedSeconds);

private:
    BuildOptions options_;
    bool started_ = false;
    std::shared_ptr<const Scene> snapshot_;
    tbb::task_group group_;
    std::unique_ptr<TraceScene> built_;
    std::exception_ptr error_;
};

}  // namespace celray::cli
