// libFuzzer target: scene file text through the strict parser and the scene checks, then a 4x4
// trace of the scene with every mesh replaced by a small built-in one (so no file is read). Every
// input must either parse and render or throw celray::Error; anything else (a crash, an assertion
// in Embree on a ray the camera made, a sanitizer report, another exception type escaping, a
// non-finite pixel) is a bug.
#include <algorithm>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <memory>

#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

namespace {
// A broken promise is reported by name, then aborts so libFuzzer keeps the input.
[[noreturn]] void violated(const char* what) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
}

// A unit sphere of 48 triangles: big enough to be seen, small enough to build in microseconds.
const std::shared_ptr<const celray::TriangleMesh>& builtInMesh() {
    static const auto mesh = std::make_shared<const celray::TriangleMesh>(celray::makeSphere(glm::vec3(0.0f), 1.0f, 6, 4));
    return mesh;
}

// The scene as the file describes it, traced at 4x4 (the camera's aspect kept within 1:4 .. 4:1)
// through the same checks the command line makes first.
void traceTiny(celray::Scene scene) {
    for (celray::SceneObject& object : scene.objects) object.mesh = builtInMesh();
    const int w = scene.image.width, h = scene.image.height;
    scene.image.width = w >= h ? 4 : std::max(1, 4 * w / h);
    scene.image.height = h >= w ? 4 : std::max(1, 4 * h / w);
    scene.image.samples = std::min(scene.image.samples, 2);
    celray::validateScene(scene);  // the aspect ratio or the mesh's extent may now be refused
    const celray::TraceScene traced(scene);
    celray::RenderOptions options;
    options.threads = 1;
    const celray::Image image = celray::render(scene, traced, options);
    for (const glm::vec4& c : image.color)
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) violated("finite pixels");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        celray::SceneDescription description = celray::parseSceneDescription(text, "fuzz/scene.json");
        // The checks the command line runs once meshes are loaded; no mesh is needed for them.
        if (description.meshPaths.size() != description.scene.objects.size()) violated("one mesh path per object");
        celray::validateScene(description.scene);
        // What a renderer derives from a valid camera must be finite.
        const glm::mat4 view = description.scene.camera.view();
        const glm::mat4 projection = description.scene.camera.projection(description.scene.image.width, description.scene.image.height);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(view[c][r]) || !std::isfinite(projection[c][r])) violated("finite view and projection");
        traceTiny(description.scene);
    } catch (const celray::Error&) {
        // A refusal with a message is the expected answer to bad input.
    }
    return 0;
}
