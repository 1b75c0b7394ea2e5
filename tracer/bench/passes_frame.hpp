#pragma once
// The cost of the render passes as `celray render --aov` pays it: a frame with its files against the
// plain frame with its own (issue 27's target: the passes run at most 2.5x the plain one). Both
// write into a scratch folder of the bench's (bench_series.hpp: removed when it ends, and by an
// interrupt).
#include "tracer/bench/bench_series.hpp"
#include <celray/trace.hpp>

namespace celray::bench {

class PassesFrame {
public:
    // render() and the PNG: what `celray render -o` does for a frame. Seconds, wall.
    double plain(const Scene& scene, const TraceScene& traced, int threads) const;
    // renderWithAovs(), the PNG and the passes' EXR: what `--aov` adds to it. Seconds, wall.
    double passes(const Scene& scene, const TraceScene& traced, int threads) const;

private:
    ScratchFolder scratch_;
};

}  // namespace celray::bench
