#pragma once
// The one status line long work shows on a terminal: redrawn in place on stderr, and nothing at all
// when stderr is a file or a pipe (logs and tests see only the lasting lines).
#include <functional>
#include <string>

namespace celray::cli {

class ProgressLine {
public:
    // "celray: <text>", replacing what the line showed before.
    static void show(const std::string& text);
    // A callback for RenderOptions::progress: "celray: <label>  42%".
    static std::function<void(double)> fraction(const std::string& label);
    // Clears the status line (if one is shown) so the next output starts on a clean line.
    static void clear();
    // A lasting line on stderr, "celray: <text>", printed below a cleared status line, with any
    // control character in `text` escaped (celray::printable). Every message goes through here.
    static void note(const std::string& text);

    // Whether a status line is on screen now; safe to call from a signal handler.
    static bool shownFromSignal();
};

}  // namespace celray::cli
