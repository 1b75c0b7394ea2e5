// An OBJ file from disk to a finished mesh: mapped, parsed (obj_parse.cpp), its materials read.
#include <celray/error.hpp>
#include "toon/mesh/mapped_file.hpp"
#include "toon/mesh/repair/mesh_finish.hpp"
#include "toon/mesh/obj/obj_materials.hpp"
#include "toon/mesh/obj/obj_parse.hpp"

namespace celray {

LoadedMesh loadObjMesh(const std::string& path, const MeshLoadOptions& options, std::chrono::steady_clock::time_point start) {
    const MappedFile file(path);
    if (!file.regular()) throw fileError(path, "cannot be read as a mesh (not a regular file)");
    if (file.empty()) throw fileError(path, "the file is empty (0 bytes)");
    if (!file.data()) throw fileError(path, "cannot be mapped into memory");
    if (file.size() >= 2 && ((file.data()[0] == '\xff' && file.data()[1] == '\xfe') || (file.data()[0] == '\xfe' && file.data()[1] == '\xff')))
        throw fileError(path, "is UTF-16 text; celray reads mesh files written in ASCII or UTF-8");
    ObjContents contents = parseObj(file.data(), file.size(), path);
    if (contents.arrays.positions.empty()) throw fileError(path, "the mesh is empty (no vertices)");
    if (contents.faces == 0)
        throw fileError(path, "has " + std::to_string(contents.arrays.positions.size()) + " vertices but no faces (points or lines only)");
    std::vector<std::string> warnings = std::move(contents.warnings);
    if (!contents.materialLibraries.empty()) {
        // Slots without names (a file with mtllib but no usemtl) have nothing to look up.
        contents.arrays.fileMaterials =
            loadObjMaterials(path, contents.materialLibraries, contents.arrays.materialNames, warnings);
    }
    MeshInput input;
    input.faces = contents.faces;
    input.repeatedIndexTriangles = contents.repeatedIndexTriangles;
    input.readStart = start;
    input.normalsComputed = contents.normalsComputed;
    if (!contents.positionOfVertex.empty())
        input.positionOfVertex = std::make_shared<const std::vector<std::uint32_t>>(std::move(contents.positionOfVertex));
    LoadedMesh loaded = finishMesh(std::move(contents.arrays), path, options, input);
    loaded.warnings.insert(loaded.warnings.begin(), warnings.begin(), warnings.end());
    return loaded;
}

}  // namespace celray
