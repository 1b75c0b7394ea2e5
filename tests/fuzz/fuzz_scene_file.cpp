// libFuzzer target: scene file text through the strict parser and the scene checks. Every input
// must either parse or throw celray::Error; anything else (a crash, a sanitizer report, another
// exception type escaping) is a bug.
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

namespace {
// A broken promise is reported by name, then aborts so libFuzzer keeps the input.
[[noreturn]] void violated(const char* what) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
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
    } catch (const celray::Error&) {
        // A refusal with a message is the expected answer to bad input.
    }
    return 0;
}
