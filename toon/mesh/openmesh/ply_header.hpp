#pragma once
// Private to toon/mesh: a PLY header parsed token by token as OpenMesh's PLY reader parses it, for
// the mesh file check's walk of the elements (mesh_file_ply.cpp).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "toon/mesh/openmesh/mesh_file_walk.hpp"

namespace celray::ply {

enum class Scalar { Unknown, Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::uint64_t sizeOf(Scalar s);
bool isFloat(Scalar s);

// How the reader reads a property: as a float (coordinates, normals, texture coordinates, float
// colours), as an integer (other colours), as the face's corner list, or skipped as one value.
// The reader skips a face's material_index too; celray takes it from this walk (Role::Slot).
enum class Role { Float, Integer, Corners, Skipped, Slot };

struct Property {
    std::string name;
    Scalar type = Scalar::Unknown;   // the entry type for a list
    Scalar countType = Scalar::Unknown;
    bool list = false;
    Role role = Role::Skipped;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

struct Header {
    bool binary = false, bigEndian = false;
    std::vector<Element> elements;
    const char* body = nullptr;
};

// The first 40 characters of s in quotes, for messages.
std::string quoted(std::string_view s);

// False when the file is not PLY at all (the reader then refuses it).
bool parseHeader(const char* data, std::size_t size, Header& header, const Fail& fail);

}  // namespace celray::ply
