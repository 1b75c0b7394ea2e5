#pragma once
// An OBJ's materials: its "mtllib" files read through tinyobjloader's MTL reader, one Material per
// slot the faces use. Nothing here fails a load: a library that cannot be read is a warning, and
// the default materials are used.
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include <celray/material.hpp>

namespace celray {

// `libraries` as the OBJ names them (relative to its folder; one line may name several files),
// `slotNames` the usemtl name of each slot ("" for faces before any usemtl). Returns one Material
// per slot, or none when no library could be read. Texture paths are resolved against the folder
// of the MTL file that names them.
std::vector<Material> loadObjMaterials(const std::string& objPath, const std::vector<std::string>& libraries,
                                       const std::vector<std::string>& slotNames, std::vector<std::string>& warnings);

// Reads MTL text (for the fuzz target and tests): adds its materials, by name, to `known`, first
// definition winning. `folder` ends with '/' or is empty. Returns what tinyobjloader warned about.
struct NamedMaterials;
std::string readMtlText(const std::string& text, const std::string& folder, NamedMaterials& known);

struct NamedMaterials {
    std::vector<std::string> names;
    std::vector<Material> materials;
    // Each name's place in `names`: a library of 400,000 materials is read in linear time.
    std::unordered_map<std::string, std::size_t> indexOf;
    std::vector<std::string> problems;  // one per material whose values could not be used
};

}  // namespace celray
