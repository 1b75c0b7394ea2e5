#pragma once
// Helpers the test files share: temporary folders, running the celray binary, scenes built in code.
#include <memory>
#include <string>

#include "toon/image/framebuffer.hpp"
#include <celray/scene.hpp>

namespace celray::testing {

// A fresh folder under the system temporary folder, removed with everything in it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

struct CommandResult {
    int exitCode = -1;      // -1 when killed by a signal
    int signal = 0;
    std::string output;     // stdout and stderr together
};

// Runs the celray executable with the given argument string (shell-quoted by the caller).
CommandResult runCelray(const std::string& arguments, int timeoutSeconds = 120);

std::string sourceDir();
bool fileExists(const std::string& path);
void writeText(const std::string& path, const std::string& text);

// A scene with one object; camera and light are set by the caller.
Scene sceneWithMesh(const TriangleMesh& mesh, int width, int height);

// Renders with the library, one sample per pixel, keeping per-pixel records.
Framebuffer renderScene(const Scene& scene, bool shadows = false, int threads = 0);

}  // namespace celray::testing
