// The PLY walk of the mesh file check: the header parsed token by token as OpenMesh's PLY reader
// parses it, then the elements up to and including "face" consumed as the reader consumes them.
//
// What the reader does that this guards against: its header loop never ends when the file ends
// before "end_header" (or a count in it does not parse); a "property" before any "element" writes
// through an empty vector; a binary coordinate or colour type it cannot convert is silently not
// consumed, so everything after it is misread; and a corner count the file cannot back loops or
// allocates without bound.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "toon/mesh/openmesh/mesh_file_check.hpp"
#include "toon/mesh/openmesh/mesh_file_walk.hpp"
#include "toon/mesh/openmesh/ply_header.hpp"

namespace celray {

namespace {

using namespace ply;


class BinaryCursor {
public:
    BinaryCursor(const char* p, const char* end, bool bigEndian) : p_(p), end_(end), big_(bigEndian) {}
    std::uint64_t left() const { return std::uint64_t(end_ - p_); }
    bool skip(std::uint64_t n) {
        if (n > left()) return false;
        p_ += n;
        return true;
    }
    bool readCount(Scalar type, std::uint64_t& value) {
        const std::uint64_t n = sizeOf(type);
        if (n > left()) return false;
        unsigned char b[4] = {0, 0, 0, 0};
        for (std::uint64_t i = 0; i < n; ++i) b[i] = static_cast<unsigned char>(p_[big_ ? n - 1 - i : i]);
        value = std::uint64_t(b[0]) | std::uint64_t(b[1]) << 8 | std::uint64_t(b[2]) << 16 | std::uint64_t(b[3]) << 24;
        p_ += n;
        return true;
    }

    // A material index: any integer type, negative values refused by the caller.
    bool readInteger(Scalar type, long long& value) {
        std::uint64_t raw = 0;
        if (!readCount(type, raw)) return false;
        const std::uint64_t bits = sizeOf(type) * 8;
        const bool isSigned = type == Scalar::Int8 || type == Scalar::Int16 || type == Scalar::Int32;
        value = isSigned && (raw >> (bits - 1)) != 0 ? (long long)raw - (1LL << bits) : (long long)raw;
        return true;
    }

private:
    const char* p_;
    const char* end_;
    bool big_;
};

std::string where(const Element& e, std::uint64_t i) {
    return e.name + " " + std::to_string(i) + " (of " + std::to_string(e.count) + ")";
}

// A face's material_index, refused when negative.
std::uint32_t slotValue(long long value, const std::string& face, const Fail& fail) {
    if (value < 0 || value > (long long)UINT32_MAX) fail(face + ": material_index " + std::to_string(value) + " is negative or out of range");
    return std::uint32_t(value);
}

bool hasSlot(const Element& e) {
    for (const Property& p : e.properties)
        if (p.role == Role::Slot) return true;
    return false;
}

void walkBinary(const Header& header, const char* end, const Fail& fail, MeshFileExtras* materials) {
    BinaryCursor in(header.body, end, header.bigEndian);
    for (const Element& e : header.elements) {
        bool corners = false;
        std::uint64_t stride = 0;
        for (const Property& p : e.properties) {
            corners |= p.role == Role::Corners && e.name == "face";
            if (p.role != Role::Corners) stride += sizeOf(p.type);  // the reader skips other lists as one value
        }
        if (!corners) {
            if (e.count * stride > in.left())
                fail("the file ends inside element " + e.name + ": " + std::to_string(e.count) + " declared, " +
                     std::to_string(e.count * stride) + " bytes needed, " + std::to_string(in.left()) + " left");
            in.skip(e.count * stride);
        } else {
            const bool slots = materials && hasSlot(e);
            if (slots) materials->slotOfFace.reserve(std::size_t(e.count));
            for (std::uint64_t i = 0; i < e.count; ++i) {
                for (const Property& p : e.properties) {
                    if (p.role == Role::Slot && slots) {
                        long long value = 0;
                        if (!in.readInteger(p.type, value)) fail("the file ends inside " + where(e, i));
                        materials->slotOfFace.push_back(slotValue(value, where(e, i), fail));
                        continue;
                    }
                    if (p.role != Role::Corners) {
                        if (!in.skip(sizeOf(p.type))) fail("the file ends inside " + where(e, i));
                        continue;
                    }
                    std::uint64_t n = 0;
                    if (!in.readCount(p.countType, n)) fail("the file ends inside " + where(e, i));
                    if (n * sizeOf(p.type) > in.left())
                        fail(where(e, i) + " declares " + std::to_string(n) + " corners but only " + std::to_string(in.left()) +
                             " bytes remain");
                    in.skip(n * sizeOf(p.type));
                }
            }
        }
        if (e.name == "face") return;  // the reader stops after the faces
    }
}

// The vertex properties that hold texture coordinates, under the names the fast binary path takes;
// -1 where the element has no such pair.
struct TexcoordColumns {
    int u = -1, v = -1;
};

TexcoordColumns texcoordColumns(const Element& e) {
    static const char* const uNames[] = {"u", "s", "texture_u"};
    static const char* const vNames[] = {"v", "t", "texture_v"};
    TexcoordColumns columns;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        if (p.list) continue;
        for (const char* n : uNames)
            if (p.name == n && columns.u < 0) columns.u = int(i);
        for (const char* n : vNames)
            if (p.name == n && columns.v < 0) columns.v = int(i);
    }
    if (columns.u < 0 || columns.v < 0) return TexcoordColumns{};
    return columns;
}

// One texture coordinate token; the walk has checked Role::Float tokens already, "texture_u" and
// "texture_v" (which the reader skips) are checked here.
float texcoordValue(std::string_view t, const Property& p, const std::string& vertex, const Fail& fail) {
    const NumberToken r = checkFloatToken(t);
    if (r == NumberToken::NonFinite) fail(vertex + " has a non-finite " + p.name + " (NaN or inf)");
    if (r != NumberToken::Ok) fail(vertex + ": " + p.name + " " + describeBadNumber(t, r, "a float"));
    return std::strtof(std::string(t).c_str(), nullptr);
}

void walkAscii(const Header& header, const char* end, const Fail& fail, MeshFileExtras* materials) {
    TextCursor in(header.body, end);
    // The reader's face loop runs to the count of the last element named "face".
    std::uint64_t faceCount = 0;
    for (const Element& e : header.elements)
        if (e.name == "face") faceCount = e.count;
    for (const Element& e : header.elements) {
        const std::uint64_t count = e.name == "face" ? faceCount : e.count;
        const bool slots = materials && e.name == "face" && hasSlot(e);
        const TexcoordColumns uv = materials && e.name == "vertex" ? texcoordColumns(e) : TexcoordColumns{};
        if (uv.u >= 0) materials->texcoords.assign(std::size_t(count), glm::vec2(0.0f));
        for (std::uint64_t i = 0; i < count; ++i) {
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const Property& p = e.properties[k];
                const std::string_view t = in.token();
                if (t.empty()) fail("the file ends inside " + where(e, i));
                if (uv.u >= 0 && (int(k) == uv.u || int(k) == uv.v))
                    materials->texcoords[std::size_t(i)][int(k) == uv.u ? 0 : 1] = texcoordValue(t, p, where(e, i), fail);
                if (p.role == Role::Skipped || (p.role == Role::Slot && !slots)) continue;
                if (p.role == Role::Slot) {
                    std::uint64_t value = 0;
                    const NumberToken r = checkIntegerToken(t, false, UINT32_MAX, &value);
                    if (r != NumberToken::Ok) fail(where(e, i) + ": material_index " + describeBadNumber(t, r, "a non-negative integer"));
                    materials->slotOfFace.push_back(std::uint32_t(value));
                    continue;
                }
                if (p.role == Role::Float) {
                    const NumberToken r = checkFloatToken(t);
                    if (r == NumberToken::NonFinite) fail(where(e, i) + " has a non-finite " + p.name + " (NaN or inf)");
                    if (r != NumberToken::Ok) fail(where(e, i) + ": " + p.name + " " + describeBadNumber(t, r, "a float"));
                } else if (p.role == Role::Integer) {
                    const NumberToken r = checkIntegerToken(t, true, INT32_MAX);
                    if (r != NumberToken::Ok) fail(where(e, i) + ": " + p.name + " " + describeBadNumber(t, r, "an integer"));
                } else {
                    std::uint64_t n = 0;
                    const NumberToken r = checkIntegerToken(t, false, UINT32_MAX, &n);
                    if (r != NumberToken::Ok) fail(where(e, i) + ": corner count " + describeBadNumber(t, r, "a count"));
                    for (std::uint64_t k = 0; k < n; ++k) {
                        const std::string_view index = in.token();
                        if (index.empty())
                            fail("the file ends inside " + where(e, i) + ", which declares " + std::to_string(n) + " corners");
                        const NumberToken ri = checkIntegerToken(index, true, UINT32_MAX);
                        if (ri != NumberToken::Ok) fail(where(e, i) + ": vertex index " + describeBadNumber(index, ri, "an integer"));
                    }
                }
            }
        }
        if (e.name == "face") return;
    }
}

bool hasVertexList(const Header& header) {
    for (const Element& e : header.elements)
        if (e.name == "vertex")
            for (const Property& p : e.properties)
                if (p.list) return true;
    return false;
}

// The file without the vertex element's list properties. OpenMesh's reader skips a vertex list as
// one value, so everything after it is misread (a valid file came out as "face 0 references
// vertex 5"); the lists hold nothing celray reads, so they are cut from the header and from every
// vertex, and the rest of the file is kept byte for byte.
std::string withoutVertexLists(const char* data, std::size_t size, const Header& header, const Fail& fail) {
    std::string out;
    // The header, line by line, less the "property list" lines of the vertex element.
    TextCursor lines(data, header.body);
    std::string_view element;
    while (!lines.atEnd()) {
        const std::string_view line = lines.line();
        TextCursor words(line.data(), line.data() + line.size());
        const std::string_view first = words.token();
        if (first == "element") element = words.token();
        if (first == "property" && words.token() == "list" && element == "vertex") continue;
        out.append(line);
        if (first == "end_header") break;
    }
    if (out.empty() || out.back() != '\n') out += '\n';
    if (!header.binary) {
        TextCursor in(header.body, data + size);
        for (const Element& e : header.elements) {
            for (std::uint64_t i = 0; i < e.count; ++i) {
                for (const Property& p : e.properties) {
                    std::string_view t = in.token();
                    if (t.empty()) fail("the file ends inside " + where(e, i));
                    std::uint64_t n = 0;
                    if (p.list && checkIntegerToken(t, false, UINT32_MAX, &n) != NumberToken::Ok)
                        fail(where(e, i) + ": list " + p.name + " count " + describeBadNumber(t, checkIntegerToken(t, false, UINT32_MAX), "a count"));
                    const bool keep = !(p.list && e.name == "vertex");
                    if (keep) out.append(t).append(" ");
                    for (std::uint64_t k = 0; k < n; ++k) {
                        t = in.token();
                        if (t.empty()) fail("the file ends inside " + where(e, i));
                        if (keep) out.append(t).append(" ");
                    }
                }
                out += '\n';
            }
            if (e.name == "vertex") break;
        }
        out.append(in.position(), data + size);
        return out;
    }
    BinaryCursor in(header.body, data + size, header.bigEndian);
    const char* at = header.body;
    for (const Element& e : header.elements) {
        for (std::uint64_t i = 0; i < e.count; ++i) {
            for (const Property& p : e.properties) {
                const char* start = at;
                std::uint64_t n = 1;
                if (p.list && !in.readCount(p.countType, n)) fail("the file ends inside " + where(e, i));
                const std::uint64_t values = n * sizeOf(p.type);
                if (!in.skip(values)) fail("the file ends inside " + where(e, i));
                at += (p.list ? sizeOf(p.countType) : 0) + values;
                if (!(p.list && e.name == "vertex")) out.append(start, at);
            }
        }
        if (e.name == "vertex") break;
    }
    out.append(at, data + size);
    return out;
}

}  // namespace

std::string checkPlyStructure(const char* data, std::size_t size, const Fail& fail, MeshFileExtras* materials) {
    Header header;
    if (!parseHeader(data, size, header, fail)) return "";
    if (hasVertexList(header)) {
        std::string rewritten = withoutVertexLists(data, size, header, fail);
        // The rewrite is checked like any file, but once: a header it cannot free of vertex lists
        // (two vertex elements, say) is refused, never rewritten again (that recursed until the
        // stack overflowed; a fuzz finding, tests/robustness/inputs/mesh/ply_two_vertex_elements.ply).
        Header again;
        if (parseHeader(rewritten.data(), rewritten.size(), again, fail) && hasVertexList(again)) {
            fail("has a vertex element whose list properties cannot be separated from the rest (more than one vertex element?)");
            return "";
        }
        checkPlyStructure(rewritten.data(), rewritten.size(), fail, materials);
        return rewritten;
    }
    std::uint64_t vertices = 0, faces = 0;
    bool hasFaces = false;
    for (const Element& e : header.elements) {
        if (e.name == "vertex") vertices = e.count;
        if (e.name == "face") faces = e.count, hasFaces = true;
    }
    if (!hasFaces || faces == 0)
        fail("has " + std::to_string(vertices) + " vertices but no faces (points or lines only)");
    if (header.binary) walkBinary(header, data + size, fail, materials);
    else walkAscii(header, data + size, fail, materials);
    return "";
}

}  // namespace celray
