// The OBJ walk of the mesh file check: line by line, the way OpenMesh's OBJ reader splits lines.
//
// The OBJ reader is bounded by its lines, so this walk is about what it does wrongly rather than
// forever: a face corner with no vertex index ("/6", "//3") trips an assertion that aborts the
// process (Debian builds OpenMesh with assertions); a corner like "a/1" makes it use an
// uninitialised index; a "v" or "vn" line it cannot parse is skipped silently, shifting every
// later index onto the wrong vertex; and "mtllib" opens whatever path the file names, so a device
// such as /dev/zero would be read without end. It also checks every face's vertex indices, because
// only here are the file's own numbers and lines known: past the reader, "f 1 2 9" is a 0-based 8.
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <vector>
#include <string>

#include "toon/mesh/mesh_file_check.hpp"
#include "toon/mesh/mesh_file_walk.hpp"

namespace celray {

namespace {

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && TextCursor::isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && TextCursor::isSpace(s.back())) s.remove_suffix(1);
    return s;
}

// What `stream >> int` accepts at the start of a component: an optional sign, then a digit.
bool startsWithInteger(std::string_view s) {
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    return i < s.size() && s[i] >= '0' && s[i] <= '9';
}

std::string shown(std::string_view s) {
    std::string out(s.substr(0, 40));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return out;
}

void checkCorner(std::string_view corner, const std::string& where, const Fail& fail) {
    if (corner.front() == '/') fail(where + "face corner '" + shown(corner) + "' has no vertex index");
    for (std::size_t slash = corner.find('/'); slash != std::string_view::npos; slash = corner.find('/')) {
        const std::string_view component = corner.substr(0, slash);
        if (!component.empty() && !startsWithInteger(component))
            fail(where + "face corner '" + shown(corner) + "': '" + shown(component) + "' is not an index");
        corner.remove_prefix(slash + 1);
    }
}

void checkVector(TextCursor& in, std::string_view keyword, const std::string& where, const Fail& fail) {
    const char* what = keyword == "v" ? "vertex" : "normal";
    for (int k = 0; k < 3; ++k) {
        const std::string_view t = in.token();
        if (t.empty()) fail(where + std::string(what) + " has fewer than three numbers");
        const NumberToken r = checkFloatToken(t);
        if (r == NumberToken::NonFinite) fail(where + std::string(what) + " has a non-finite value (NaN or inf)");
        if (r != NumberToken::Ok) fail(where + std::string(what) + " " + describeBadNumber(t, r, "a float"));
    }
}

// The vertex index of a corner ("9", "-1", "9/4/2") as written, or false when it is not a number
// (checkCorner has refused that already where it matters). Saturates far beyond any vertex count.
bool vertexIndex(std::string_view corner, long long& index) {
    const std::string_view text = corner.substr(0, corner.find('/'));
    if (!startsWithInteger(text)) return false;
    std::size_t i = (text[0] == '+' || text[0] == '-') ? 1 : 0;
    long long magnitude = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) magnitude = std::min(magnitude * 10 + (text[i] - '0'), 1LL << 40);
    index = text[0] == '-' ? -magnitude : magnitude;
    return true;
}

// OpenMesh's reader takes a positive index against every vertex of the file (it reads them first),
// a negative one against the vertices above the face's line, as the OBJ format counts them.
void checkFaceIndices(TextCursor& in, std::size_t face, std::size_t verticesAbove, std::size_t verticesInFile,
                      const std::string& where, const Fail& fail) {
    for (std::string_view corner = in.token(); !corner.empty(); corner = in.token()) {
        long long index = 0;
        if (!vertexIndex(corner, index)) continue;
        const bool inRange = index > 0 ? std::size_t(index) <= verticesInFile : index < 0 && std::size_t(-index) <= verticesAbove;
        if (inRange) continue;  // the message only when needed: a large file has tens of millions of corners
        const std::string which = where + "face " + std::to_string(face);
        if (index == 0) fail(which + " has vertex index 0 (OBJ counts vertices from 1)");
        if (index > 0) fail(which + " references vertex " + std::to_string(index) + ", but the file has " + std::to_string(verticesInFile) + " vertices");
        fail(which + " references vertex " + std::to_string(index) + " (counting back from the face), but only " + std::to_string(verticesAbove) +
             " vertices come before it");
    }
}

// Whether the reader makes a face of this line: it drops repeated vertices from a face and adds
// none with fewer than three left, so the faces the importer sees are only these.
bool readerAddsFace(TextCursor corners, std::size_t verticesAbove) {
    long long distinct[2] = {0, 0};
    int found = 0;
    for (std::string_view corner = corners.token(); !corner.empty(); corner = corners.token()) {
        long long index = 0;
        if (!vertexIndex(corner, index)) continue;  // the reader skips a corner it cannot read too
        if (index < 0) index += (long long)verticesAbove + 1;  // the same vertex written both ways is one
        if ((found > 0 && index == distinct[0]) || (found > 1 && index == distinct[1])) continue;
        if (found == 2) return true;
        distinct[found++] = index;
    }
    return false;
}

// The vertices the reader will have: one per "v" line (a "v" line it cannot read is refused below).
std::size_t countVertices(const char* data, std::size_t size) {
    TextCursor lines(data, data + size);
    std::size_t vertices = 0;
    while (!lines.atEnd()) {
        const std::string_view line = trimmed(lines.line());
        TextCursor in(line.data(), line.data() + line.size());
        if (in.token() == "v") ++vertices;
    }
    return vertices;
}

void checkMaterialLibrary(std::string_view name, const std::string& path, const std::string& where, const Fail& fail) {
    // The reader opens the name relative to the OBJ file's folder, as it is written.
    const auto slash = path.rfind('/');
    const std::string library = (slash == std::string::npos ? std::string("./") : path.substr(0, slash + 1)) + std::string(name);
    struct stat st {};
    if (::stat(library.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        fail(where + "mtllib names " + shown(name) + ", which is not a regular file");
}

}  // namespace

void checkObjStructure(const char* data, std::size_t size, const std::string& path, const Fail& fail, FaceMaterials* materials) {
    const std::size_t verticesInFile = countVertices(data, size);
    std::size_t verticesAbove = 0, faces = 0;
    // "usemtl NAME" groups: each distinct name a slot in order of first use by a face; faces before
    // any usemtl form the unnamed group "" (slot 0 when it has faces).
    std::vector<std::uint32_t> slotOfFace;
    std::vector<std::string> names;
    std::string current;
    std::uint32_t currentSlot = 0;
    bool currentKnown = false, anyUsemtl = false;
    TextCursor lines(data, data + size);
    for (std::size_t number = 1; !lines.atEnd(); ++number) {
        const std::string_view line = trimmed(lines.line());
        if (line.empty() || line[0] == '#') continue;
        TextCursor in(line.data(), line.data() + line.size());
        const std::string_view keyword = in.token();
        const std::string where = "line " + std::to_string(number) + ": ";
        if (keyword == "v" || keyword == "vn") {
            checkVector(in, keyword, where, fail);
            if (keyword == "v") ++verticesAbove;
        } else if (keyword == "f") {
            TextCursor indices = in, corners = in;
            for (std::string_view corner = in.token(); !corner.empty(); corner = in.token()) checkCorner(corner, where, fail);
            checkFaceIndices(indices, ++faces, verticesAbove, verticesInFile, where, fail);
            if (!materials || !readerAddsFace(corners, verticesAbove)) continue;
            if (!currentKnown) {
                const auto it = std::find(names.begin(), names.end(), current);
                currentSlot = std::uint32_t(it - names.begin());
                if (it == names.end()) names.push_back(current);
                currentKnown = true;
            }
            slotOfFace.push_back(currentSlot);
        } else if (keyword == "usemtl") {
            // The name is the rest of the line, as modelling tools write names with spaces.
            current = std::string(trimmed(std::string_view(in.position(), std::size_t(line.data() + line.size() - in.position()))));
            currentKnown = false;
            anyUsemtl = true;
        } else if (keyword == "mtllib") {
            checkMaterialLibrary(trimmed(std::string_view(in.position(), std::size_t(line.data() + line.size() - in.position()))), path,
                                 where, fail);
        }
    }
    if (materials && anyUsemtl) {
        materials->slotOfFace = std::move(slotOfFace);
        materials->names = std::move(names);
    }
}

}  // namespace celray
