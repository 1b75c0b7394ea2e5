// libFuzzer target: bytes as a .gltf or .glb (the container is told by its magic, as for files)
// -> tinygltf's parse -> celray's glTF walk (extensions, accessors with their bounds, strips and
// fans, flat normals, node transforms, materials and textures, cameras, lights) -> the flattened
// mesh through the mesh checks. No file is read: external buffers are refused. Every input must
// either give a mesh that keeps the loader's promises or throw celray::Error.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include "toon/mesh/gltf/gltf_content.hpp"

namespace {

[[noreturn]] void violated(const char* what) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
}

void check(const celray::GltfContent& content, const celray::TriangleMesh& mesh) {
    if (mesh.triangles.empty() || mesh.normals.size() != mesh.positions.size()) violated("triangles, one normal per vertex");
    if (!mesh.texcoords.empty() && mesh.texcoords.size() != mesh.positions.size()) violated("one texture coordinate per vertex");
    for (const glm::uvec3& t : mesh.triangles)
        if (t.x >= mesh.vertexCount() || t.y >= mesh.vertexCount() || t.z >= mesh.vertexCount()) violated("indices in range");
    if (mesh.fileMaterials.size() < mesh.slotCount()) violated("a file material for every slot");
    if (content.materials.size() != content.materialNames.size() || content.materials.size() != content.materialNotes.size())
        violated("one name and note per material");
    for (const celray::GltfInstance& i : content.instances)
        if (i.mesh >= content.meshes.size()) violated("instances name existing meshes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        std::vector<std::string> warnings;
        const tinygltf::Model model = celray::parseGltf(bytes, "fuzz.gltf", "", warnings);
        const celray::GltfContent content = celray::gltfContent(model, "fuzz.gltf");
        const celray::LoadedMesh loaded = celray::meshFromArrays(celray::flattenGltf(content), "fuzz.gltf");
        check(content, *loaded.mesh);
    } catch (const celray::Error&) {
        // A refusal is a correct outcome.
    }
    return 0;
}
