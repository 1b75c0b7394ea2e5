#pragma once
// The loop over a sequence's frames that render and raster share: --skip-existing, one lasting
// line per finished frame that scripts and farm logs can parse,
//     celray: frame 12 of 240, 0.21 s -> out.0012.png
//     celray: frame 13 of 240, skipped: out.0013.png exists
// and, on a terminal, the status line with the frame under way and the time left at the mean
// pace of the frames so far.
#include <functional>
#include <string>
#include <vector>

#include "tracer/cli/frame_sequence.hpp"

namespace celray::cli {

// Renders one frame to its files (paths: the outputs' patterns with the frame number put in);
// `label` starts its status line ("frame 3 of 9, 12 s left, tracing").
using FrameRenderer = std::function<void(int frame, const std::vector<std::string>& paths, const std::string& label)>;

// Runs `render` for each of the plan's frames in order. A single still (no frame options) gets no
// frame line, as before sequences existed.
void runFrames(const FramePlan& plan, bool skipExisting, const std::vector<std::string>& patterns, const FrameRenderer& render);

}  // namespace celray::cli
