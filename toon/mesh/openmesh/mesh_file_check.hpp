#pragma once
// A structural check of a mesh file before OpenMesh's readers see it.
//
// The readers trust what a file declares. A PLY header without "end_header" makes the header loop
// spin forever; a face that claims four billion corners, or an OFF header that promises more than
// the file holds, makes them loop or allocate without bound; a number the stream cannot parse
// leaves the stream failed while the loops keep running on the declared counts. This pass walks
// the file token by token (text) or byte by byte (binary) exactly as the readers will, converting
// nothing, and refuses the file with a message that says what is wrong and where. A file it
// accepts is one whose every count is backed by data, so the readers' loops are bounded by the
// file's size.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

// What the walk sees anyway and the readers pass on to no importer: the material slot of each face
// as the file lists its faces (a PLY face's "material_index", an OBJ's "usemtl" groups), and an
// ASCII PLY's vertex texture coordinates (OpenMesh's PLY reader knows only "u v" and "s t", and
// only when asked; the walk takes "texture_u texture_v" too, as the fast binary path does).
struct MeshFileExtras {
    std::vector<std::uint32_t> slotOfFace;  // per face the reader makes, in order; empty: the file gives no slots
    std::vector<std::string> names;         // OBJ: the slot names in slot order ("" for faces before any usemtl)
    std::vector<glm::vec2> texcoords;       // ASCII PLY: per vertex, as stored; empty: the file gives none
};

// `extension` is lower case with the dot (".ply"). Throws Error("<path>: <what>"); files of other
// formats, and files that cannot be opened, are left to the reader. Returns the bytes the reader
// must read instead of the file, where the file is valid but the reader would misread it (a PLY
// whose vertex element has list properties comes back without them), and "" otherwise.
// `materials`, when given, receives the faces' slots.
std::string checkMeshFileStructure(const std::string& path, const std::string& extension, MeshFileExtras* materials = nullptr);

// Checks bytes already in memory (the fuzz targets and tests use it directly); returns as above.
std::string checkMeshBytes(const char* data, std::size_t size, const std::string& path, const std::string& extension,
                           MeshFileExtras* materials = nullptr);

}  // namespace celray
