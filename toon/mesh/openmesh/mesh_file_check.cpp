#include "toon/mesh/openmesh/mesh_file_check.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include <celray/error.hpp>
#include "toon/mesh/mapped_file.hpp"
#include "toon/mesh/openmesh/mesh_file_walk.hpp"

namespace celray {

namespace {

// OpenMesh's binary STL test: the size must be exactly what the triangle count in the header says.
void checkStl(const char* data, std::size_t size, const Fail& fail) {
    std::size_t i = 0;
    while (i < size && (data[i] == ' ' || (data[i] >= '\t' && data[i] <= '\r'))) ++i;
    if (size - i >= 5 && strncasecmp(data + i, "solid", 5) == 0) {  // ASCII, or binary with an unlucky header
        // The ASCII reader turns "vertex nan 0 0" into a NaN vertex where the other formats refuse
        // it; refuse it here the same way (a binary file that only starts with "solid" is left be).
        if (std::memchr(data, '\0', std::min<std::size_t>(size, 84))) return;
        TextCursor in(data + i, data + size);
        std::size_t vertex = 0;
        for (std::string_view t = in.token(); !t.empty(); t = in.token()) {
            const bool isVertex = t == "vertex";
            if (!isVertex && t != "normal") continue;
            for (int k = 0; k < 3; ++k) {
                const std::string_view number = in.token();
                const NumberToken r = checkFloatToken(number);
                if (r == NumberToken::NonFinite || r == NumberToken::OutOfRange)
                    fail(std::string(isVertex ? "vertex " + std::to_string(vertex) + " has a non-finite coordinate"
                                              : "a facet has a non-finite normal") + " (" + describeBadNumber(number, r, "a float") + ")");
            }
            vertex += isVertex;
        }
        return;
    }
    if (size < 84) fail("neither an ASCII STL (it does not start with \"solid\") nor a binary STL (shorter than its 84-byte header)");
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, data + 80, 4);
    const std::uint64_t expected = 84 + 50ull * triangles;
    if (expected != size)
        fail("neither an ASCII STL (it does not start with \"solid\") nor a complete binary STL (its header declares " +
             std::to_string(triangles) + " triangles, " + std::to_string(expected) + " bytes, but the file has " +
             std::to_string(size) + ")");
}

// A UTF-8 byte-order mark before a text header: "OFF", "ply", or an ASCII STL's "solid" (a binary
// STL's 80 header bytes may start with any three bytes, and are left as they are).
bool startsWithByteOrderMark(const char* data, std::size_t size, const std::string& extension) {
    if (size < 3 || std::memcmp(data, "\xEF\xBB\xBF", 3) != 0) return false;
    if (extension == ".off" || extension == ".ply") return true;
    if (extension != ".stl") return false;
    std::size_t i = 3;
    while (i < size && (data[i] == ' ' || (data[i] >= '\t' && data[i] <= '\r'))) ++i;
    return size - i >= 5 && strncasecmp(data + i, "solid", 5) == 0;
}

}  // namespace

std::string checkMeshBytes(const char* data, std::size_t size, const std::string& path, const std::string& extension,
                           MeshFileExtras* materials) {
    const Fail fail = [&path](const std::string& what) { throw fileError(path, what); };
    if (size >= 2 && ((data[0] == '\xff' && data[1] == '\xfe') || (data[0] == '\xfe' && data[1] == '\xff')))
        fail("is UTF-16 text; celray reads mesh files written in ASCII or UTF-8");
    if (startsWithByteOrderMark(data, size, extension)) {
        // The readers would not know the header behind a UTF-8 byte-order mark: they read the rest.
        const std::string replacement = checkMeshBytes(data + 3, size - 3, path, extension, materials);
        return replacement.empty() ? std::string(data + 3, size - 3) : replacement;
    }
    if (extension == ".ply") return checkPlyStructure(data, size, fail, materials);
    if (extension == ".off") checkOffStructure(data, size, fail);
    else if (extension == ".stl") checkStl(data, size, fail);
    return "";
}

std::string checkMeshFileStructure(const std::string& path, const std::string& extension, MeshFileExtras* materials) {
    const MappedFile file(path);
    if (file.empty()) throw fileError(path, "the file is empty (0 bytes)");
    if (!file.data()) return "";  // empty, unreadable or special: the reader reports it
    return checkMeshBytes(file.data(), file.size(), path, extension, materials);
}

}  // namespace celray
