#include "tests/support/test_support.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <sys/wait.h>

#include "tracer/embree/renderer.hpp"
#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include <celray/trace.hpp>

namespace celray::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
    std::random_device device;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path candidate = fs::temp_directory_path() / ("celray-test-" + std::to_string(device()));
        std::error_code ec;
        if (fs::create_directory(candidate, ec)) {
            path_ = candidate.string();
            return;
        }
    }
    throw std::runtime_error("cannot create a temporary folder");
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
}

std::string sourceDir() { return CELRAY_SOURCE_DIR; }

bool fileExists(const std::string& path) { return fs::exists(path); }

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

Scene sceneWithMesh(const TriangleMesh& mesh, int width, int height) {
    Scene scene;
    scene.source = "test scene";
    scene.image.width = width;
    scene.image.height = height;
    SceneObject object;
    object.mesh = std::make_shared<TriangleMesh>(mesh);
    scene.objects.push_back(object);
    return scene;
}

Framebuffer renderScene(const Scene& scene, bool shadows, int threads) {
    Scene withShadows = scene;
    withShadows.shadows = shadows;
    const TraceScene traced(withShadows);
    RenderOptions options;
    options.threads = threads;
    FramebufferOptions records;
    records.keepRecords = true;
    return renderFramebuffer(withShadows, traced, options, records);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::string sceneDescriptionError(const std::string& json) {
    return errorOf([&] { parseSceneDescription(json, "scene.json"); });
}

}  // namespace celray::testing
