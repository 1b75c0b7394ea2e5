#pragma once
// The names outputs give a scene's objects and materials (Cryptomatte's manifests, the passes'
// objectId / materialId): an object's "name", else "object<index>"; a material slot's name from its
// mesh file (OBJ usemtl, glTF material), else "<object name>/material<slot>". Materials of the
// same name are one material (one id), as Cryptomatte merges equal names.
#include <cstdint>
#include <string>
#include <vector>

#include <celray/scene.hpp>

namespace celray {

std::string objectName(const Scene& scene, std::size_t object);

struct MaterialNames {
    std::vector<std::string> names;  // distinct, in order of first use over objects and slots
    // slotIndex[object][slot]: index into names; slot = the mesh's material slot of a triangle
    // for an object with slots (SceneObject::hasMaterialSlots), else 0.
    std::vector<std::vector<std::uint32_t>> slotIndex;

    std::uint32_t of(const Scene& scene, std::size_t object, std::uint32_t triangle) const;
};

MaterialNames materialNames(const Scene& scene);

}  // namespace celray
