// libFuzzer target: bytes -> a temporary mesh file -> loadMesh (structure check, OpenMesh reader,
// validation) -> a framed scene -> the Embree scene -> a tiny render. The first byte picks the
// format, so one corpus covers all four readers. Every input must either load and render or throw
// celray::Error.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <celray/error.hpp>
#include <celray/framing.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

namespace {

// A broken promise is reported by name, then aborts so libFuzzer keeps the input.
[[noreturn]] void violated(const char* what) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
}

// One file per process, rewritten for every input; the extension is what selects the reader.
std::string temporaryPath(const char* extension) {
    const char* folder = std::getenv("TMPDIR");
    return std::string(folder && *folder ? folder : "/tmp") + "/celray-fuzz-" + std::to_string(::getpid()) + extension;
}

void exercise(const celray::LoadedMesh& loaded) {
    const celray::TriangleMesh& mesh = *loaded.mesh;
    // What the loader promises about a mesh it returns.
    if (mesh.triangles.empty() || mesh.normals.size() != mesh.positions.size()) violated("triangles, one normal per vertex");
    for (const glm::uvec3& t : mesh.triangles)
        if (t.x >= mesh.vertexCount() || t.y >= mesh.vertexCount() || t.z >= mesh.vertexCount()) violated("indices in range");
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) violated("finite positions");
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) violated("finite normals");
    }
    celray::Scene scene;
    scene.source = mesh.source;
    scene.image.width = 6;
    scene.image.height = 4;
    celray::SceneObject object;
    object.mesh = loaded.mesh;
    scene.objects.push_back(object);
    celray::frameScene(scene);
    celray::placeLightBehindEye(scene);
    scene.shadows = true;
    celray::validateScene(scene);  // may refuse, e.g. a mesh too large for float precision to frame
    const celray::TraceScene traced(scene);
    celray::RenderOptions options;
    options.threads = 1;
    const celray::Image image = celray::render(scene, traced, options);
    for (const glm::vec4& c : image.color)
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) violated("finite pixels");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static const char* extensions[] = {".obj", ".ply", ".off", ".stl"};
    const std::string path = temporaryPath(extensions[data[0] % 4]);
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return 0;
    if (size > 1) std::fwrite(data + 1, 1, size - 1, file);
    std::fclose(file);
    try {
        exercise(celray::loadMesh(path));
    } catch (const celray::Error&) {
        // A refusal with a message is the expected answer to bad input.
    }
    std::remove(path.c_str());
    return 0;
}
