#include "tracer/cli/frame_sequence.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <celray/framing.hpp>
#include <celray/turntable.hpp>
#include "toon/scene/scene_animation.hpp"
#include "tracer/cli/usage_error.hpp"

namespace celray::cli {

namespace {

// A frame number: digits only, 0..kMaxFrameNumber.
bool parseFrameNumber(const std::string& text, int& out) {
    if (text.empty() || text.size() > 8) return false;
    for (char c : text)
        if (c < '0' || c > '9') return false;
    const long value = std::strtol(text.c_str(), nullptr, 10);
    if (value > kMaxFrameNumber) return false;
    out = int(value);
    return true;
}

struct Range {
    int first = 1, last = 1, step = 1;
};

Range parseRange(const std::string& text) {
    const std::string expected = ": expected A-B or A-B:STEP, frame numbers 0 to " + std::to_string(kMaxFrameNumber) +
                                 " with A <= B and STEP >= 1, e.g. 1-240 or 1-240:10";
    Range range;
    const std::size_t dash = text.find('-');
    const std::size_t colon = text.find(':');
    const std::string last = text.substr(dash == std::string::npos ? 0 : dash + 1,
                                         colon == std::string::npos ? std::string::npos : colon - dash - 1);
    if (dash == std::string::npos || (colon != std::string::npos && colon < dash) || !parseFrameNumber(text.substr(0, dash), range.first) ||
        !parseFrameNumber(last, range.last) || range.first > range.last ||
        (colon != std::string::npos && (!parseFrameNumber(text.substr(colon + 1), range.step) || range.step < 1)))
        throw UsageError("--frames " + text + expected);
    if ((long long)(range.last - range.first) / range.step + 1 > kMaxFramesPerRun)
        throw UsageError("--frames " + text + ": more than " + std::to_string(kMaxFramesPerRun) + " frames in one run; split the range");
    return range;
}

// Where the pattern is: [begin, end) and the width the number is padded to.
struct Pattern {
    std::size_t begin = std::string::npos, end = 0;
    int width = 1;
};

// The patterns in the file name (the folder may hold '#' or '%' of its own).
std::vector<Pattern> findPatterns(const std::string& path) {
    std::vector<Pattern> found;
    const std::size_t slash = path.find_last_of('/');
    std::size_t i = slash == std::string::npos ? 0 : slash + 1;
    while (i < path.size()) {
        if (path[i] == '#') {
            Pattern p;
            p.begin = i;
            while (i < path.size() && path[i] == '#') ++i;
            p.end = i;
            p.width = int(p.end - p.begin);
            found.push_back(p);
            continue;
        }
        if (path[i] == '%') {
            std::size_t j = i + 1;
            int width = 1;
            if (j < path.size() && path[j] == '0' && j + 1 < path.size() && path[j + 1] >= '1' && path[j + 1] <= '9') {
                width = path[j + 1] - '0';
                j += 2;
            }
            if (j < path.size() && path[j] == 'd') {
                found.push_back(Pattern{i, j + 1, width});
                i = j + 1;
                continue;
            }
        }
        ++i;
    }
    return found;
}

}  // namespace

void addFrameArguments(CLI::App& command, FrameArguments& args) {
    command.add_option("--frame", args.frame, "render frame K of the sequence (the turntable's angle; the output's frame pattern)");
    command.add_option("--frames", args.frames,
                       "render frames A to B, every STEP-th (A-B[:STEP]); -o and --aov name a pattern: out.####.png or out.%04d.png");
    command.add_option("--turntable", args.turntable,
                       "orbit the camera about its target's up axis, N frames a revolution, frame 1 the scene's camera "
                       "(camera.turntable; 0: none); alone it renders frames 1 to N")
        ->check(CLI::Range(0, kMaxTurntableFrames));
    command.add_option("--fps", args.fps, "frames a second of a glTF animation (default: the scene's \"fps\", else 24): frame K shows time (K-1)/fps")
        ->check(CLI::Range(0.001, 100000.0));
    command.add_flag("--skip-existing", args.skipExisting, "skip the frames whose output files exist (outputs are only ever written whole)");
}

void checkFrameArguments(const FrameArguments& args) {
    int frame = 0;
    if (!args.frame.empty() && !parseFrameNumber(args.frame, frame))
        throw UsageError("--frame " + args.frame + ": expected a frame number, 0 to " + std::to_string(kMaxFrameNumber));
    if (!args.frames.empty()) parseRange(args.frames);
    if (!args.frame.empty() && !args.frames.empty()) throw UsageError("--frame and --frames: give one of them");
    // Written to fail for NaN, which passes CLI11's range check.
    if (args.fps != 0.0 && !(args.fps >= 0.001 && args.fps <= 100000.0)) throw UsageError("--fps: expected frames a second, 0.001 to 100000");
}

FramePlan planFrames(const FrameArguments& args, int sceneTurntable, const std::vector<std::pair<std::string, std::string>>& outputs) {
    checkFrameArguments(args);
    FramePlan plan;
    plan.turntable = args.turntable >= 0 ? args.turntable : sceneTurntable;
    plan.fps = args.fps > 0.0 ? args.fps : 24.0;
    plan.fpsGiven = args.fps > 0.0;
    Range range;
    if (!args.frame.empty()) {
        parseFrameNumber(args.frame, range.first);
        range.last = range.first;
    } else if (!args.frames.empty()) {
        range = parseRange(args.frames);
    } else if (plan.turntable > 0) {
        range.last = plan.turntable;
    }
    plan.sequence = !args.frame.empty() || !args.frames.empty() || plan.turntable > 0;
    plan.frames.clear();
    for (long long k = range.first; k <= range.last; k += range.step) plan.frames.push_back(int(k));
    plan.last = range.last;
    for (const auto& [option, path] : outputs) {
        const std::size_t patterns = findPatterns(path).size();
        if (patterns > 1) throw UsageError(option + " " + path + ": the file name holds " + std::to_string(patterns) + " frame patterns; give it one");
        if (plan.frames.size() > 1 && patterns == 0)
            throw UsageError(option + " " + path + ": " + std::to_string(plan.frames.size()) +
                             " frames need a frame pattern in the file name, e.g. out.####.png or out.%04d.png");
    }
    return plan;
}

bool hasFramePattern(const std::string& path) { return !findPatterns(path).empty(); }

std::string framePath(const std::string& pattern, int frame) {
    const std::vector<Pattern> found = findPatterns(pattern);
    if (found.empty()) return pattern;
    char number[32];
    std::snprintf(number, sizeof number, "%0*d", found.front().width, frame);
    return pattern.substr(0, found.front().begin) + number + pattern.substr(found.front().end);
}

void useAnimation(FramePlan& plan, std::shared_ptr<const SceneAnimation> animation) {
    if (animation && !plan.fpsGiven && animation->fps > 0.0) plan.fps = animation->fps;
    plan.animation = std::move(animation);
}

double frameSeconds(const FramePlan& plan, int frame) { return double(frame - 1) / plan.fps; }

void applyFrame(const FramePlan& plan, int frame, const Scene& base, bool bareMesh, Scene& out) {
    out.camera = base.camera;
    out.lights = base.lights;
    Camera posed = base.camera;
    if (plan.animation) {
        poseScene(*plan.animation, frameSeconds(plan, frame), base, out);
        posed = out.camera;
    }
    if (plan.turntable > 0) out.camera = turntableCamera(posed, frame, plan.turntable);
    // Frame 1 keeps the scene's light as it is (bit for bit the still).
    if (bareMesh && out.camera.eye != base.camera.eye) placeLightBehindEye(out);
}

bool frameDone(const std::vector<std::string>& paths) {
    for (const std::string& path : paths) {
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error) || std::filesystem::file_size(path, error) == 0 || error) return false;
    }
    return true;
}

std::string durationText(double seconds) {
    char text[48];
    if (!(seconds >= 0.0)) seconds = 0.0;
    if (seconds < 60.0) std::snprintf(text, sizeof text, "%.1f s", seconds);
    else if (seconds < 3600.0) std::snprintf(text, sizeof text, "%d min %02d s", int(seconds / 60.0), int(seconds) % 60);
    else std::snprintf(text, sizeof text, "%d h %02d min", int(seconds / 3600.0), int(seconds / 60.0) % 60);
    return text;
}

}  // namespace celray::cli
