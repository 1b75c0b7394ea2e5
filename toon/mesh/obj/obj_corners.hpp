#pragma once
// Internal to the OBJ reader (obj_parse.hpp): turning face corners into vertices, and "usemtl"
// groups into material slots, once every chunk of the file has been parsed.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

constexpr std::uint32_t kObjNone = 0xFFFFFFFFu;  // a corner without vt or vn; a slot a face did not fill

struct ObjCorner {
    std::uint32_t position = kObjNone, texcoord = kObjNone, normal = kObjNone;  // 0-based
};

// What the parallel passes leave: the file's elements, and triangles as corner numbers.
struct ObjParsed {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    std::vector<ObjCorner> corners;            // in file order; position kObjNone where a repeat was dropped
    std::vector<glm::uvec3> triangles;         // corner numbers, or position numbers when `cornersArePositions`
    std::vector<std::uint32_t> groupOfTriangle;  // index into usemtlNames, kObjNone before the first usemtl
    std::vector<std::string> usemtlNames;        // every usemtl line's name, in file order
    bool cornersArePositions = false;            // no face has vt or vn: no corner array at all
    bool useTexcoords = false, useNormals = false;
};

struct ObjVertices {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::uvec3> triangles;
    bool normalsComputed = false;
    // Each vertex's position in the file, where corners split some (empty where none is split).
    std::vector<std::uint32_t> positionOfVertex;
};

// Drops the triangles a face did not fill (kObjNone), keeping their groups alongside.
void compactObjTriangles(ObjParsed& parsed);

// One vertex per position for its first corner's (vt, vn), another for each other combination.
ObjVertices resolveObjVertices(ObjParsed& parsed);

// Slots in order of first use by a triangle; faces before any usemtl are the group "" (a slot only
// when such faces exist). Empty results when the file has no usemtl.
void assignObjSlots(const ObjParsed& parsed, std::vector<std::uint32_t>& slots, std::vector<std::string>& names);

}  // namespace celray
