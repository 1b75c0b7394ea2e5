#include "toon/mesh/obj/obj_parse.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <unordered_set>

#include <tbb/parallel_for.h>

#include <celray/error.hpp>
#include "toon/mesh/obj/obj_corners.hpp"
#include "toon/mesh/obj/obj_text.hpp"

namespace celray {

namespace {

using namespace obj;

struct LineError {
    std::size_t line = 0;  // 0: none
    std::string what;
};

// What the first pass learns of a chunk; prefix sums of these place the second pass's output.
struct ChunkCounts {
    std::size_t lines = 0, positions = 0, normals = 0, texcoords = 0, faces = 0, corners = 0, triangleSlots = 0;
    std::size_t cornersWithTexcoord = 0, cornersWithNormal = 0;
    std::vector<std::string> usemtl, mtllib;
    LineError error;
};

// Where the second pass writes a chunk's elements, and how much it saw above them.
struct ChunkStart {
    std::size_t line = 1, positions = 0, normals = 0, texcoords = 0, faces = 0, corners = 0, triangles = 0, usemtl = 0;
};

struct ChunkFill {
    std::size_t repeatedFaces = 0, faces = 0;
    LineError error;
};

void countChunk(const char* begin, const char* end, ChunkCounts& counts) {
    ChunkLines lines(begin, end, 1);
    std::string_view line;
    std::size_t number = 0;
    while (lines.next(line, number)) {
        Tokens in(line);
        const std::string_view keyword = in.next();
        if (keyword.empty() || keyword[0] == '#') continue;
        if (keyword == "v") ++counts.positions;
        else if (keyword == "vn") ++counts.normals;
        else if (keyword == "vt") ++counts.texcoords;
        else if (keyword == "f") {
            ++counts.faces;
            std::size_t corners = 0;
            for (std::string_view corner = in.next(); !corner.empty(); corner = in.next(), ++corners) {
                CornerText text;
                if (!readCorner(corner, text)) {
                    CornerText unused;
                    std::string problem = cornerProblem(corner, unused);
                    counts.error = LineError{number, problem.empty() ? "face corner '" + shown(corner) + "' is malformed" : problem};
                    return;
                }
                counts.cornersWithTexcoord += text.present[1];
                counts.cornersWithNormal += text.present[2];
            }
            counts.corners += corners;
            counts.triangleSlots += corners >= 3 ? corners - 2 : 0;
        } else if (keyword == "usemtl") {
            counts.usemtl.emplace_back(in.rest());
        } else if (keyword == "mtllib") {
            counts.mtllib.emplace_back(in.rest());
        }
        // o, g, s, l, p and every other statement: accepted, nothing celray renders.
    }
    counts.lines = lines.nextLine() - 1;
}

struct FillTarget {
    ObjParsed& parsed;
    std::size_t positionsInFile, normalsInFile, texcoordsInFile;
};

// Part `part` (0 vertex, 1 texture coordinate, 2 normal) of a corner as the file writes it.
std::string_view indexText(std::string_view corner, int part) {
    for (int k = 0; k < part; ++k) corner.remove_prefix(std::min(corner.size(), corner.find('/') + 1));
    return corner.substr(0, corner.find('/'));
}

// A corner's 1-based (or negative, relative) index as a 0-based one, or a message. `written` is the
// index as the file has it: the value is saturated at kIndexSaturation, the message quotes the file.
std::string resolveIndex(long long index, std::string_view written, std::size_t above, std::size_t inFile, std::size_t face,
                         const char* what, const char* plural, std::uint32_t& out) {
    if (index > 0 && std::size_t(index) <= inFile) {
        out = std::uint32_t(index - 1);
        return "";
    }
    if (index < 0 && std::size_t(-index) <= above) {
        out = std::uint32_t(std::size_t(above) - std::size_t(-index));
        return "";
    }
    const std::string which = "face " + std::to_string(face);
    if (index == 0) return which + " has " + what + " index 0 (OBJ counts " + plural + " from 1)";
    const std::string number = written.size() <= 40 ? std::string(written) : shown(written) + "...";
    if (index > 0) return which + " references " + what + " " + number + ", but the file has " + std::to_string(inFile) + " " + plural;
    return which + " references " + what + " " + number + " (counting back from the face), but only " + std::to_string(above) + " " +
           plural + " come before it";
}

void fillChunk(const char* begin, const char* end, const ChunkStart& start, std::size_t stopLine, const FillTarget& target,
               ChunkFill& fill) {
    ObjParsed& out = target.parsed;
    ChunkLines lines(begin, end, start.line);
    std::size_t positions = start.positions, normals = start.normals, texcoords = start.texcoords, faces = start.faces;
    std::size_t corners = start.corners, triangles = start.triangles, usemtl = start.usemtl;
    std::vector<ObjCorner> face;
    std::unordered_set<std::uint32_t> seen;
    std::vector<CornerText> cornerTexts;
    std::vector<std::string_view> cornerTokens;  // as written, for the messages
    std::vector<ObjCorner> cornersOfFace;
    std::string_view line;
    std::size_t number = 0;
    const auto fail = [&](std::string what) { fill.error = LineError{number, std::move(what)}; };
    while (lines.next(line, number) && number < stopLine) {
        Tokens in(line);
        const std::string_view keyword = in.next();
        if (keyword.empty() || keyword[0] == '#') continue;
        if (keyword == "v" || keyword == "vn") {
            float xyz[3];
            const bool isPosition = keyword == "v";
            const std::string problem = parseVector(in, isPosition ? "vertex" : "normal", 3, xyz);
            if (!problem.empty()) return fail(problem);
            (isPosition ? out.positions[positions++] : out.normals[normals++]) = glm::vec3(xyz[0], xyz[1], xyz[2]);
        } else if (keyword == "vt") {
            float uv[2];
            const std::string problem = parseVector(in, "texture coordinate", 1, uv);
            if (!problem.empty()) return fail(problem);
            out.texcoords[texcoords++] = glm::vec2(uv[0], uv[1]);
        } else if (keyword == "usemtl") {
            ++usemtl;
        } else if (keyword == "f") {
            ++faces;
            face.clear();
            seen.clear();
            // Vertex indices first, then texture coordinates and normals: the message names the
            // position that is out of range before a missing vt or vn.
            cornerTexts.clear();
            cornerTokens.clear();
            for (std::string_view token = in.next(); !token.empty(); token = in.next()) {
                cornerTokens.push_back(token);
                cornerTexts.emplace_back();
                readCorner(token, cornerTexts.back());  // well formed: the first pass checked it
            }
            const std::size_t written = cornerTexts.size();
            cornersOfFace.resize(written);
            for (std::size_t k = 0; k < written; ++k) {
                const std::string problem =
                    resolveIndex(cornerTexts[k].index[0], indexText(cornerTokens[k], 0), positions, target.positionsInFile, faces, "vertex",
                                 "vertices", cornersOfFace[k].position);
                if (!problem.empty()) return fail(problem);
            }
            for (std::size_t k = 0; k < written; ++k) {
                const CornerText& text = cornerTexts[k];
                ObjCorner& c = cornersOfFace[k];
                c.texcoord = c.normal = kObjNone;
                std::string problem;
                if (text.present[1])
                    problem = resolveIndex(text.index[1], indexText(cornerTokens[k], 1), texcoords, target.texcoordsInFile, faces,
                                           "texture coordinate", "texture coordinates", c.texcoord);
                if (problem.empty() && text.present[2])
                    problem = resolveIndex(text.index[2], indexText(cornerTokens[k], 2), normals, target.normalsInFile, faces, "normal",
                                           "normals", c.normal);
                if (!problem.empty()) return fail(problem);
            }
            for (const ObjCorner& c : cornersOfFace) {
                // A corner repeating a position is dropped, as OpenMesh's reader drops it. Long
                // polygons look repeats up in a set, so a face of n corners costs n, not n * n.
                if (face.size() == 32 && seen.empty())
                    for (const ObjCorner& k : face) seen.insert(k.position);
                const bool repeat = face.size() < 32 ? std::any_of(face.begin(), face.end(), [&](const ObjCorner& k) { return k.position == c.position; })
                                                     : !seen.insert(c.position).second;
                if (!repeat) face.push_back(c);
            }
            const std::size_t slots = written >= 3 ? written - 2 : 0;
            const std::uint32_t group = usemtl == 0 ? kObjNone : std::uint32_t(usemtl - 1);
            // Three corners or more, fewer of them distinct: a degenerate polygon, counted and
            // warned. Fewer written (an empty "f", "f 1 2") describe no area; skipped like OpenMesh.
            if (face.size() < 3) fill.repeatedFaces += written >= 3;
            else ++fill.faces;
            for (std::size_t k = 0; k < slots; ++k) {
                glm::uvec3 t(kObjNone);
                if (k + 2 < face.size()) {
                    if (out.cornersArePositions) t = glm::uvec3(face[0].position, face[k + 1].position, face[k + 2].position);
                    else t = glm::uvec3(std::uint32_t(corners), std::uint32_t(corners + k + 1), std::uint32_t(corners + k + 2));
                }
                out.triangles[triangles + k] = t;
                if (!out.groupOfTriangle.empty()) out.groupOfTriangle[triangles + k] = group;
            }
            if (!out.cornersArePositions) {
                for (std::size_t k = 0; k < face.size(); ++k) out.corners[corners + k] = face[k];
                corners += written;
            }
            triangles += slots;
        }
    }
}

// Chunk starts: the first line start at or after each multiple of `chunkBytes`.
std::vector<std::size_t> chunkStarts(const char* data, std::size_t size, std::size_t chunkBytes) {
    std::vector<std::size_t> starts{0};
    while (true) {
        std::size_t from = starts.back() + std::max<std::size_t>(chunkBytes, 1);
        const char* newline = nullptr;
        while (from < size) {
            newline = static_cast<const char*>(std::memchr(data + from, '\n', size - from));
            if (!newline || !continues(data, newline)) break;
            from = std::size_t(newline - data) + 1;
            newline = nullptr;
        }
        if (!newline || std::size_t(newline - data) + 1 >= size) break;
        starts.push_back(std::size_t(newline - data) + 1);
    }
    return starts;
}

void checkIndexable(std::size_t count, const char* what, const std::string& name) {
    if (count >= kObjNone) throw fileError(name, "has " + std::to_string(count) + " " + what + "; celray numbers them in 32 bits");
}

[[noreturn]] void throwFirst(const std::vector<const LineError*>& errors, const std::string& name) {
    const LineError* first = nullptr;
    for (const LineError* e : errors)
        if (e->line != 0 && (!first || e->line < first->line)) first = e;
    throw fileError(name, "line " + std::to_string(first->line) + ": " + first->what);
}

}  // namespace

ObjContents parseObj(const char* data, std::size_t size, const std::string& name, std::size_t chunkBytes) {
    // A UTF-8 byte-order mark (Windows editors write one) would make the first line's keyword
    // unknown, dropping a "v" and shifting every index after it. It is on line 1: no line moves.
    if (size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0) {
        data += 3;
        size -= 3;
    }
    const std::vector<std::size_t> starts = chunkStarts(data, size, chunkBytes);
    const std::size_t chunks = starts.size();
    const auto chunkEnd = [&](std::size_t c) { return data + (c + 1 < chunks ? starts[c + 1] : size); };
    std::vector<ChunkCounts> counts(chunks);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) { countChunk(data + starts[c], chunkEnd(c), counts[c]); });

    // Places, and the first chunk the first pass refused: the second pass runs up to its bad line,
    // so the error reported is the first in the file whichever pass finds it.
    std::vector<ChunkStart> place(chunks);
    std::size_t usable = chunks, stopLine = SIZE_MAX;
    ChunkStart total;
    std::size_t cornersWithTexcoord = 0, cornersWithNormal = 0;
    ObjParsed parsed;
    ObjContents result;
    for (std::size_t c = 0; c < chunks; ++c) {
        place[c] = total;
        const ChunkCounts& k = counts[c];
        if (k.error.line != 0) {
            usable = c + 1;
            stopLine = total.line + k.error.line - 1;
            break;
        }
        total.line += k.lines;
        total.positions += k.positions;
        total.normals += k.normals;
        total.texcoords += k.texcoords;
        total.faces += k.faces;
        total.corners += k.corners;
        total.triangles += k.triangleSlots;
        total.usemtl += k.usemtl.size();
        cornersWithTexcoord += k.cornersWithTexcoord;
        cornersWithNormal += k.cornersWithNormal;
        for (const std::string& n : k.usemtl) parsed.usemtlNames.push_back(n);
        for (const std::string& n : k.mtllib) result.materialLibraries.push_back(n);
    }
    if (usable == chunks) {
        checkIndexable(total.positions, "vertices", name);
        checkIndexable(total.corners, "face corners", name);
        checkIndexable(total.triangles, "triangles", name);
    }
    // With an error ahead, counts of the chunks before it are complete; the refused chunk's are
    // not needed past its bad line, and the arrays are sized for what the pass will write.
    if (usable < chunks || counts[usable - 1].error.line != 0) {
        const ChunkCounts& k = counts[usable - 1];
        total.positions += k.positions;
        total.normals += k.normals;
        total.texcoords += k.texcoords;
        total.corners += k.corners;
        total.triangles += k.triangleSlots;
    }
    parsed.cornersArePositions = cornersWithTexcoord == 0 && cornersWithNormal == 0;
    parsed.useTexcoords = cornersWithTexcoord > 0;
    // Normals on some corners only: all computed, as they were when the reader kept one per vertex.
    parsed.useNormals = cornersWithNormal > 0 && cornersWithNormal == total.corners;
    if (cornersWithNormal > 0 && !parsed.useNormals)
        result.warnings.push_back(name + ": " + std::to_string(total.corners - cornersWithNormal) +
                                  " face corners have no normal; all normals computed from the faces");
    parsed.positions.resize(total.positions);
    parsed.normals.resize(total.normals);
    parsed.texcoords.resize(total.texcoords);
    if (!parsed.cornersArePositions) parsed.corners.resize(total.corners);
    parsed.triangles.resize(total.triangles);
    if (!parsed.usemtlNames.empty()) parsed.groupOfTriangle.resize(total.triangles);

    std::vector<ChunkFill> fills(usable);
    const FillTarget target{parsed, total.positions, total.normals, total.texcoords};
    tbb::parallel_for(std::size_t(0), usable, [&](std::size_t c) {
        fillChunk(data + starts[c], chunkEnd(c), place[c], c + 1 == usable ? stopLine : SIZE_MAX, target, fills[c]);
    });
    std::vector<const LineError*> errors;
    for (const ChunkFill& f : fills) errors.push_back(&f.error);
    if (usable < chunks || counts[usable - 1].error.line != 0) {
        LineError& e = counts[usable - 1].error;
        e.line = stopLine;
        errors.push_back(&e);
    }
    for (const LineError* e : errors)
        if (e->line != 0) throwFirst(errors, name);

    for (const ChunkFill& f : fills) {
        result.faces += f.faces;
        result.repeatedIndexTriangles += f.repeatedFaces;
    }
    compactObjTriangles(parsed);
    assignObjSlots(parsed, result.arrays.materialSlots, result.arrays.materialNames);
    ObjVertices vertices = resolveObjVertices(parsed);
    checkIndexable(vertices.positions.size(), "vertices after splitting corners", name);
    result.arrays.positions = std::move(vertices.positions);
    result.arrays.normals = std::move(vertices.normals);
    result.arrays.texcoords = std::move(vertices.texcoords);
    result.arrays.triangles = std::move(vertices.triangles);
    result.normalsComputed = vertices.normalsComputed;
    result.positionOfVertex = std::move(vertices.positionOfVertex);
    return result;
}

}  // namespace celray
