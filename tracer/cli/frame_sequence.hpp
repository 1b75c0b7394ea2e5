#pragma once
// Sequences of frames (render, raster): --frame K, --frames A-B[:STEP], --turntable N and
// --skip-existing, and output names with a frame pattern, `out.####.png` (the frame number
// zero-padded to the run of #) or `out.%04d.png` (printf's %d / %0Nd). What a frame shows comes
// from its number alone (the turntable's angle, <celray/turntable.hpp>), so frame K of a sequence
// is byte for byte frame K rendered alone: a farm can split a sequence anywhere.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <celray/scene.hpp>
#include <celray/scene_file.hpp>

namespace celray::cli {

struct FrameArguments {
    std::string frame;     // --frame K
    std::string frames;    // --frames A-B[:STEP]
    int turntable = -1;    // --turntable N; -1: the scene's camera.turntable
    bool skipExisting = false;
    double fps = 0.0;      // --fps: frame K of an animation shows time (K-1)/fps; 0: the scene's "fps", else 24
};

void addFrameArguments(CLI::App& command, FrameArguments& args);

// The largest frame number, and the most frames one run may be asked for.
inline constexpr int kMaxFrameNumber = 9999999;
inline constexpr int kMaxFramesPerRun = 1000000;

struct FramePlan {
    std::vector<int> frames{1};  // the frame numbers to render, in order
    bool sequence = false;       // frames were asked for: per-frame lines, patterns expanded
    int last = 1;                // the range's last frame ("frame 3 of 9")
    int turntable = 0;           // frames a revolution; 0: the camera stays
    double fps = 24.0;
    // The scene's glTF animation (LoadedScene::animation); null: nothing moves but a turntable's camera.
    std::shared_ptr<const SceneAnimation> animation;
    bool fpsGiven = false;  // --fps was given: it beats the scene's "fps"
};

// Sets the plan's animation and, unless --fps was given, the scene's frame rate.
void useAnimation(FramePlan& plan, std::shared_ptr<const SceneAnimation> animation);

// The seconds frame `frame` shows: (frame - 1) / fps.
double frameSeconds(const FramePlan& plan, int frame);

// Checks the options' syntax before anything is loaded; throws UsageError naming the option.
void checkFrameArguments(const FrameArguments& args);

// The frames to render once the scene's own turntable is known. A turntable without --frame or
// --frames renders one revolution, frames 1..N. Outputs (-o, --aov) must hold a frame pattern when
// more than one frame is rendered; throws UsageError naming the option otherwise.
FramePlan planFrames(const FrameArguments& args, int sceneTurntable, const std::vector<std::pair<std::string, std::string>>& outputs);

// Whether the path holds a frame pattern (a run of '#', or %d / %0Nd).
bool hasFramePattern(const std::string& path);

// The path with its frame pattern replaced by the frame number; a path without one unchanged.
std::string framePath(const std::string& pattern, int frame);

// The scene of frame `frame`: posed at time (frame - 1) / fps of its animation (the objects' models,
// a glTF scene's camera and lights), then its camera turned by the turntable (a bare mesh's light
// follows it, as the framing rule promises). The meshes never change, so one TraceScene serves all
// (refit where models moved: TraceScene::update).
void applyFrame(const FramePlan& plan, int frame, const Scene& base, bool bareMesh, Scene& out);

// With --skip-existing: whether every one of this frame's files is there already. Outputs are
// written to a temporary and renamed, so a file that exists is complete.
bool frameDone(const std::vector<std::string>& paths);

// "12.3 s", "4 min 05 s", "2 h 03 min": a duration for the status line.
std::string durationText(double seconds);

}  // namespace celray::cli
