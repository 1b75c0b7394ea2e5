#pragma once
// The cost of the render passes as `celray render --aov` pays it: a frame with its files against the
// plain frame with its own (issue 27's target: the passes run at most 2.5x the plain one). Both
// write into a temporary folder of the bench's, removed when it ends.
#include <string>

#include <celray/trace.hpp>

namespace celray::bench {

class PassesFrame {
public:
    PassesFrame();  // makes the folder
    ~PassesFrame();
    PassesFrame(const PassesFrame&) = delete;
    PassesFrame& operator=(const PassesFrame&) = delete;

    // render() and the PNG: what `celray render -o` does for a frame. Seconds, wall.
    double plain(const Scene& scene, const TraceScene& traced, int threads) const;
    // renderWithAovs(), the PNG and the passes' EXR: what `--aov` adds to it. Seconds, wall.
    double passes(const Scene& scene, const TraceScene& traced, int threads) const;

private:
    std::string folder_;
};

}  // namespace celray::bench
