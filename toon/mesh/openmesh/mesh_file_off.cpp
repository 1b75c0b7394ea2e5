// The OFF walk of the mesh file check: the header line, the counts, and then vertices and faces
// consumed exactly as OpenMesh's OFF reader consumes them.
//
// The reader's face loop reuses its vertex-count variable for each face's corner count and never
// checks the stream, so a single unreadable token makes every later face loop over the vertex
// count; and a corner count the file cannot back loops four billion times. Every number the
// reader will parse is therefore checked to parse, and every count to be backed by data.
#include <algorithm>
#include <cstdint>
#include <cstring>

#include <celray/error.hpp>
#include "toon/mesh/openmesh/mesh_file_walk.hpp"

namespace celray {

namespace {

struct OffHeader {
    bool texcoords = false, colors = false, normals = false, binary = false;
};

// OpenMesh's can_u_read: [ST][C][N][4][n]OFF[ BINARY]; false when it is not OFF at all.
bool parseHeaderLine(std::string_view line, OffHeader& header, const Fail& fail) {
    std::size_t i = 0;
    if (line.substr(0, 2) == "ST") header.texcoords = true, i = 2;
    if (i < line.size() && line[i] == 'C') header.colors = true, ++i;
    if (i < line.size() && line[i] == 'N') header.normals = true, ++i;
    if (i < line.size() && (line[i] == '4' || line[i] == 'n')) fail("OFF header " + std::string(line.substr(0, 20)) + ": only 3D vertices are supported");
    if (line.substr(i, 3) != "OFF") return false;
    header.binary = line.size() >= i + 4 + 6 && line.substr(i + 4, 6) == "BINARY";
    // The reader takes the whole first line as the header and looks for the counts on the next:
    // "OFF 4 2 0" would lose them (and read as an empty mesh).
    const std::string_view rest = line.substr(std::min(line.size(), i + 3 + (header.binary ? 7 : 0)));
    if (!header.binary && rest.find_first_not_of(" \t\r") != std::string_view::npos)
        fail("the header line \"" + std::string(line.substr(0, 40)) +
             "\" holds more than OFF: the OFF reader takes the vertex, face and edge counts from the next line, so put them there");
    return true;
}

std::string nth(std::uint64_t i, std::uint64_t n, const char* what) {
    return std::string(what) + " " + std::to_string(i) + " (of " + std::to_string(n) + ")";
}

// True when `text` is empty or more faces (a count, then that many indices), as a file with
// several faces on a line has: the reader reads those as it reads faces on lines of their own.
bool onlyWholeFaces(std::string_view text) {
    TextCursor words(text.data(), text.data() + text.size());
    for (std::string_view t = words.token(); !t.empty(); t = words.token()) {
        std::uint64_t corners = 0;
        if (checkIntegerToken(t, false, UINT32_MAX, &corners) != NumberToken::Ok) return false;
        for (std::uint64_t c = 0; c < corners; ++c)
            if (checkIntegerToken(words.token(), true, UINT32_MAX) != NumberToken::Ok) return false;
    }
    return true;
}

void walkAscii(TextCursor& in, const OffHeader& header, const Fail& fail) {
    std::uint64_t counts[3] = {0, 0, 0};
    const char* names[3] = {"vertex count", "face count", "edge count"};
    for (int k = 0; k < 3; ++k) {
        const std::string_view t = in.token();
        if (t.empty()) fail("OFF header ends before the vertex, face and edge counts");
        const NumberToken r = checkIntegerToken(t, false, UINT32_MAX, &counts[k]);
        if (r != NumberToken::Ok) fail(std::string("OFF header: ") + names[k] + " " + describeBadNumber(t, r, "a count"));
    }
    const std::uint64_t vertices = counts[0], faces = counts[1];
    const int floatsPerVertex = header.normals ? 6 : 3;
    for (std::uint64_t v = 0; v < vertices; ++v) {
        for (int k = 0; k < floatsPerVertex; ++k) {
            const std::string_view t = in.token();
            if (t.empty()) fail("the file ends inside " + nth(v, vertices, "vertex"));
            const NumberToken r = checkFloatToken(t);
            if (r == NumberToken::NonFinite) fail("vertex " + std::to_string(v) + " has a non-finite coordinate or normal (NaN or inf)");
            if (r != NumberToken::Ok) fail("vertex " + std::to_string(v) + ": " + describeBadNumber(t, r, "a float"));
        }
        in.line();  // colours and texture coordinates: the rest of the line, read as text
    }
    for (std::uint64_t f = 0; f < faces; ++f) {
        const std::string_view t = in.token();
        if (t.empty()) fail("the file ends before " + nth(f, faces, "face"));
        std::uint64_t corners = 0;
        const NumberToken r = checkIntegerToken(t, false, UINT32_MAX, &corners);
        if (r != NumberToken::Ok) fail("face " + std::to_string(f) + ": corner count " + describeBadNumber(t, r, "a count"));
        for (std::uint64_t c = 0; c < corners; ++c) {
            const std::string_view index = in.token();
            if (index.empty())
                fail("the file ends inside " + nth(f, faces, "face") + ", which declares " + std::to_string(corners) + " corners");
            const NumberToken ri = checkIntegerToken(index, true, UINT32_MAX);
            if (ri != NumberToken::Ok) fail("face " + std::to_string(f) + ": vertex index " + describeBadNumber(index, ri, "an integer"));
        }
        if (header.colors) {
            in.line();
        } else {
            // Without the C in the header the reader takes whatever follows the indices for the
            // next face's corner count: a face colour would be misread (as "corner count '1.0'").
            TextCursor peek = in;
            const std::string_view rest = peek.line();
            if (!onlyWholeFaces(rest)) {
                TextCursor words(rest.data(), rest.data() + rest.size());
                std::size_t extra = 0;
                while (!words.token().empty()) ++extra;
                fail("face " + std::to_string(f) + ": " + std::to_string(extra) + " more numbers follow its " + std::to_string(corners) +
                     " vertex indices on the same line (a face colour?); the OFF reader reads those only when the header "
                     "line is COFF, so write COFF or remove them");
            }
        }
    }
}

std::uint32_t readLe32(const char* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

void walkBinary(const char* p, const char* end, const OffHeader& header, const Fail& fail) {
    auto left = [&] { return std::uint64_t(end - p); };
    if (left() < 12) fail("binary OFF ends before the vertex, face and edge counts");
    const std::uint64_t vertices = readLe32(p), faces = readLe32(p + 4);
    // Three floats, then normal, colour (three 32-bit values without alpha) and texture coordinates.
    const std::uint64_t stride = 12 + (header.normals ? 12 : 0) + (header.colors ? 12 : 0) + (header.texcoords ? 8 : 0);
    // Geomview's binary OFF is big-endian; the reader reads little-endian only. Counts that make
    // sense byte-swapped and not as they stand say which this file is.
    const std::uint64_t swapped = __builtin_bswap32(std::uint32_t(vertices));
    if (vertices * stride > left() - 12 && swapped * stride <= left() - 12)
        fail("binary OFF in big-endian byte order (its counts read " + std::to_string(swapped) + " vertices big-endian, " +
             std::to_string(vertices) + " little-endian); the OFF reader reads little-endian binary OFF only");
    p += 12;
    if (vertices * stride > left())
        fail("binary OFF declares " + std::to_string(vertices) + " vertices (" + std::to_string(vertices * stride) +
             " bytes) but only " + std::to_string(left()) + " bytes follow the header");
    p += vertices * stride;
    for (std::uint64_t f = 0; f < faces; ++f) {
        if (left() < 4) fail("the file ends before " + nth(f, faces, "face"));
        const std::uint64_t corners = readLe32(p);
        p += 4;
        if (corners * 4 > left())
            fail(nth(f, faces, "face") + " declares " + std::to_string(corners) + " corners but only " + std::to_string(left()) +
                 " bytes remain");
        p += corners * 4;
    }
}

}  // namespace

void checkOffStructure(const char* data, std::size_t size, const Fail& fail) {
    TextCursor in(data, data + size);
    std::string_view first = in.line();
    while (!first.empty() && (first.back() == '\n' || first.back() == '\r')) first.remove_suffix(1);
    OffHeader header;
    // Not left to the reader: behind a byte-order mark the file reaches OpenMesh as a stream, which
    // it reads by its extension alone, with the header options of whatever file it checked last.
    if (!parseHeaderLine(first, header, fail))
        fail("the first line \"" + echoed(first.substr(0, 40)) + "\" is not an OFF header ([ST][C][N]OFF, then BINARY or nothing)");
    if (header.binary) walkBinary(in.position(), data + size, header, fail);
    else walkAscii(in, header, fail);
}

}  // namespace celray
