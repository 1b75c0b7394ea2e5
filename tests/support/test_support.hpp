#pragma once
// Helpers the test files share: temporary folders, scenes built in code (and, through process.hpp,
// running the celray binary).
#include <functional>
#include <memory>
#include <string>

#include "toon/image/framebuffer.hpp"
#include <celray/scene.hpp>
#include "tests/support/process.hpp"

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

std::string sourceDir();
bool fileExists(const std::string& path);
void writeText(const std::string& path, const std::string& text);

// A scene with one object; camera and light are set by the caller.
Scene sceneWithMesh(const TriangleMesh& mesh, int width, int height);

// Renders with the library, one sample per pixel, keeping per-pixel records.
Framebuffer renderScene(const Scene& scene, bool shadows = false, int threads = 0);

// The message of the celray::Error that `f` throws; "" when it throws none.
std::string errorOf(const std::function<void()>& f);

// The message parseSceneDescription gives for this scene file text (named scene.json); "" if none.
std::string sceneDescriptionError(const std::string& json);

}  // namespace celray::testing
