#include "toon/scene/gltf_placements.hpp"

#include <map>
#include <utility>

#include <celray/error.hpp>
#include "toon/mesh/repair/mesh_finish.hpp"

namespace celray {

FinishedGltf finishGltfPlacements(const GltfContent& content, const std::string& path, const MeshLoadOptions& options) {
    FinishedGltf out;
    out.rig = content.rig;
    std::map<std::pair<std::size_t, bool>, std::size_t> partOf;  // (glTF mesh, mirrored) -> part
    for (const GltfInstance& instance : content.instances) {
        if (content.meshes[instance.mesh].triangles.empty()) continue;
        const bool mirrored = glm::determinant(glm::mat3(instance.world)) < 0.0f;
        const auto [it, fresh] = partOf.try_emplace({instance.mesh, mirrored}, out.parts.size());
        if (fresh) {
            MeshArrays arrays = content.meshes[instance.mesh];
            if (mirrored)
                for (glm::uvec3& t : arrays.triangles) std::swap(t.y, t.z);
            const std::string name = content.meshes.size() == 1 ? path : path + " (mesh \"" + printable(content.summaries[instance.mesh].name) + "\")";
            out.parts.push_back(finishMesh(std::move(arrays), name, options, MeshInput()));
        }
        out.placements.push_back({it->second, instance.world, instance.node, instance.visit});
    }
    return out;
}

}  // namespace celray
