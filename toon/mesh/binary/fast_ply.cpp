// Binary PLY straight into the flat arrays: the header through ply_header (the same token rules
// as OpenMesh's reader and the structure check), then the vertex element (fixed size) and the
// face element read in parallel. Faces that are all triangles (the common case, checked by one
// parallel pass over the counts) are records of fixed size; otherwise one serial pass finds each
// face's offset and a prefix sum over the fan sizes places each face's triangles, after which the
// faces are again cut in parallel. Every output element has its own slot, so the result does not
// depend on the thread count.
#include "toon/mesh/binary/fast_binary_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/openmesh/ply_header.hpp"

namespace celray {

namespace {

using namespace ply;

struct NotFast {};  // leaves the fast path: the readers' path takes the file

constexpr std::size_t kGrain = 1 << 14;

template <typename Bits>
Bits loadBits(const char* p, bool big) {
    Bits v;
    std::memcpy(&v, p, sizeof v);
    if (big) {
        if constexpr (sizeof v == 2) v = Bits(__builtin_bswap16(v));
        if constexpr (sizeof v == 4) v = Bits(__builtin_bswap32(v));
        if constexpr (sizeof v == 8) v = Bits(__builtin_bswap64(v));
    }
    return v;
}

// A float property as the reader converts it: a double narrowed to float.
float readFloat(const char* p, Scalar type, bool big) {
    if (type == Scalar::Float64) {
        const std::uint64_t bits = loadBits<std::uint64_t>(p, big);
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return float(d);
    }
    const std::uint32_t bits = loadBits<std::uint32_t>(p, big);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

long long readInteger(const char* p, Scalar type, bool big) {
    switch (type) {
        case Scalar::Int8: return static_cast<signed char>(*p);
        case Scalar::UInt8: return static_cast<unsigned char>(*p);
        case Scalar::Int16: return std::int16_t(loadBits<std::uint16_t>(p, big));
        case Scalar::UInt16: return loadBits<std::uint16_t>(p, big);
        case Scalar::Int32: return std::int32_t(loadBits<std::uint32_t>(p, big));
        case Scalar::UInt32: return loadBits<std::uint32_t>(p, big);
        default: throw NotFast{};
    }
}

// Where a vertex's fields lie in its record; -1: the file has no such property.
struct VertexLayout {
    std::uint64_t stride = 0;
    long long offset[8] = {-1, -1, -1, -1, -1, -1, -1, -1};  // x y z nx ny nz u v
    Scalar type[8] = {};
};

int fieldOf(const std::string& name) {
    static const char* const names[][3] = {{"x", "", ""},   {"y", "", ""},   {"z", "", ""},
                                          {"nx", "", ""},  {"ny", "", ""},  {"nz", "", ""},
                                          {"u", "s", "texture_u"}, {"v", "t", "texture_v"}};
    for (int f = 0; f < 8; ++f)
        for (const char* n : names[f])
            if (*n && name == n) return f;
    return -1;
}

VertexLayout vertexLayout(const Element& e) {
    VertexLayout layout;
    for (const Property& p : e.properties) {
        if (p.list) throw NotFast{};  // the structure check rewrites such a file for the reader
        const int f = fieldOf(p.name);
        if (f >= 0) {
            // A field given twice, or a texture coordinate stored as an integer: the readers' way.
            if (layout.offset[f] >= 0 || !isFloat(p.type)) throw NotFast{};
            layout.offset[f] = (long long)layout.stride;
            layout.type[f] = p.type;
        }
        layout.stride += sizeOf(p.type);
    }
    for (int f = 0; f < 3; ++f)
        if (layout.offset[f] < 0) throw NotFast{};
    const int normals = (layout.offset[3] >= 0) + (layout.offset[4] >= 0) + (layout.offset[5] >= 0);
    if (normals != 0 && normals != 3) throw NotFast{};  // a partial normal: the reader's own rule
    return layout;
}

void readVertices(const char* body, std::uint64_t count, const VertexLayout& layout, bool big, MeshArrays& out) {
    const bool normals = layout.offset[3] >= 0, texcoords = layout.offset[6] >= 0 && layout.offset[7] >= 0;
    resizeOnHugePages(out.positions, std::size_t(count));
    if (normals) resizeOnHugePages(out.normals, std::size_t(count));
    if (texcoords) resizeOnHugePages(out.texcoords, std::size_t(count));
    auto field = [&](const char* record, int f) { return readFloat(record + layout.offset[f], layout.type[f], big); };
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, std::size_t(count), kGrain), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const char* record = body + i * layout.stride;
            out.positions[i] = glm::vec3(field(record, 0), field(record, 1), field(record, 2));
            if (normals) out.normals[i] = glm::vec3(field(record, 3), field(record, 4), field(record, 5));
            if (texcoords) out.texcoords[i] = glm::vec2(field(record, 6), field(record, 7));
        }
    });
}

struct FaceLayout {
    Scalar countType = Scalar::Unknown, indexType = Scalar::Unknown;
    std::uint64_t tail = 0;       // bytes after the corner list
    long long slotOffset = -1;    // material_index, from the end of the corner list
    Scalar slotType = Scalar::Unknown;
};

FaceLayout faceLayout(const Element& e) {
    FaceLayout layout;
    bool corners = false;
    for (const Property& p : e.properties) {
        if (p.role == Role::Corners) {
            // The header parser drops what precedes the corners, as the reader does: they come first.
            if (corners || layout.tail != 0) throw NotFast{};
            corners = true;
            layout.countType = p.countType;
            layout.indexType = p.type;
            continue;
        }
        if (p.list || !corners) throw NotFast{};  // the reader reads another list as one value
        if (p.role == Role::Slot) {
            if (layout.slotOffset >= 0) throw NotFast{};
            layout.slotOffset = (long long)layout.tail;
            layout.slotType = p.type;
        }
        layout.tail += sizeOf(p.type);
    }
    if (!corners) throw NotFast{};
    return layout;
}

// The faces, fan-triangulated as the importer does; `offsets` holds each face's byte offset from
// `body`, or is empty when every face is a triangle record of `fixedSize` bytes.
void cutFaces(const char* body, std::uint64_t faces, const FaceLayout& layout, bool big, std::uint32_t vertexCount,
              const std::vector<std::uint64_t>& offsets, std::uint64_t fixedSize, const std::vector<std::uint64_t>& firstTriangle,
              FastMeshArrays& out) {
    const std::uint64_t countSize = sizeOf(layout.countType), indexSize = sizeOf(layout.indexType);
    const bool slots = layout.slotOffset >= 0;
    std::vector<glm::uvec3>& triangles = out.arrays.triangles;
    std::vector<unsigned char> repeated;
    resizeOnHugePages(repeated, triangles.size());
    std::vector<std::uint32_t>& faceSlots = out.arrays.materialSlots;
    const bool failed = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, std::size_t(faces), kGrain), false,
        [&](const auto& range, bool bad) {
            for (std::size_t f = range.begin(); f != range.end() && !bad; ++f) {
                const char* record = body + (offsets.empty() ? f * fixedSize : offsets[f]);
                const std::uint64_t n = offsets.empty() ? 3 : std::uint64_t(readInteger(record, layout.countType, big));
                const char* index = record + countSize;
                auto corner = [&](std::uint64_t k, std::uint32_t& v) {
                    // The reader holds an index as an int: a uint32 past INT_MAX turns negative.
                    const long long value = (long long)std::int32_t(std::uint32_t(readInteger(index + k * indexSize, layout.indexType, big)));
                    if (value < 0 || value >= (long long)vertexCount) return false;
                    v = std::uint32_t(value);
                    return true;
                };
                std::uint32_t slot = 0;
                if (slots) {
                    const long long value = readInteger(index + n * indexSize + std::uint64_t(layout.slotOffset), layout.slotType, big);
                    if (value < 0 || value > (long long)UINT32_MAX) {
                        bad = true;
                        continue;
                    }
                    slot = std::uint32_t(value);
                }
                std::size_t t = std::size_t(offsets.empty() ? f : firstTriangle[f]);
                std::uint32_t first = 0, previous = 0, current = 0;
                for (std::uint64_t k = 0; k < n; ++k) {
                    if (!corner(k, current)) {
                        bad = true;
                        break;
                    }
                    if (k == 0) first = current;
                    if (k >= 2) {
                        triangles[t] = glm::uvec3(first, previous, current);
                        repeated[t] = first == previous || previous == current || first == current;
                        if (slots) faceSlots[t] = slot;
                        ++t;
                    }
                    previous = current;
                }
            }
            return bad;
        },
        [](bool a, bool b) { return a || b; });
    if (failed) throw NotFast{};
    // Triangles with a repeated corner are dropped and counted, the others keep their order.
    if (std::find(repeated.begin(), repeated.end(), 1) == repeated.end()) return;
    std::size_t kept = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (repeated[t]) continue;
        if (slots) faceSlots[kept] = faceSlots[t];
        triangles[kept++] = triangles[t];
    }
    out.repeatedIndexTriangles = triangles.size() - kept;
    triangles.resize(kept);
    if (slots) faceSlots.resize(kept);
}

void readFaces(const char* body, std::uint64_t left, std::uint64_t faces, const FaceLayout& layout, bool big, std::uint32_t vertexCount,
               FastMeshArrays& out) {
    const std::uint64_t countSize = sizeOf(layout.countType), indexSize = sizeOf(layout.indexType);
    const std::uint64_t triangleSize = countSize + 3 * indexSize + layout.tail;
    // All triangles? One parallel look at the counts where the records would be.
    bool allTriangles = faces * triangleSize <= left;
    if (allTriangles)
        allTriangles = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, std::size_t(faces), kGrain), true,
            [&](const auto& range, bool all) {
                for (std::size_t f = range.begin(); f != range.end() && all; ++f)
                    all = readInteger(body + f * triangleSize, layout.countType, big) == 3;
                return all;
            },
            [](bool a, bool b) { return a && b; });
    std::vector<std::uint64_t> offsets, firstTriangle;
    std::uint64_t triangles = faces;
    if (!allTriangles) {
        offsets.resize(std::size_t(faces));
        firstTriangle.resize(std::size_t(faces));
        std::uint64_t at = 0;
        triangles = 0;
        for (std::uint64_t f = 0; f < faces; ++f) {
            if (countSize > left - at) throw NotFast{};
            const long long n = readInteger(body + at, layout.countType, big);
            if (n < 0) throw NotFast{};
            const std::uint64_t size = countSize + std::uint64_t(n) * indexSize + layout.tail;
            if (size > left - at) throw NotFast{};
            offsets[f] = at;
            firstTriangle[f] = triangles;
            triangles += n >= 3 ? std::uint64_t(n) - 2 : 0;
            at += size;
        }
        for (std::uint64_t f = 0; f < faces; ++f)
            if (readInteger(body + offsets[f], layout.countType, big) < 3) ++out.repeatedIndexTriangles;
    }
    resizeOnHugePages(out.arrays.triangles, std::size_t(triangles));
    if (layout.slotOffset >= 0) resizeOnHugePages(out.arrays.materialSlots, std::size_t(triangles));
    const std::size_t shortFaces = out.repeatedIndexTriangles;
    cutFaces(body, faces, layout, big, vertexCount, offsets, triangleSize, firstTriangle, out);
    out.repeatedIndexTriangles += shortFaces;
    out.faces = std::size_t(faces);
}

FastMeshArrays readPly(const char* data, std::size_t size) {
    Header header;
    const Fail fail = [](const std::string&) { throw NotFast{}; };
    if (!parseHeader(data, size, header, fail) || !header.binary) throw NotFast{};
    FastMeshArrays out;
    const char* at = header.body;
    const char* end = data + size;
    bool vertices = false;
    for (const Element& e : header.elements) {
        const std::uint64_t left = std::uint64_t(end - at);
        if (e.name == "vertex") {
            if (vertices) throw NotFast{};
            vertices = true;
            const VertexLayout layout = vertexLayout(e);
            if (e.count > UINT32_MAX || e.count * layout.stride > left) throw NotFast{};
            readVertices(at, e.count, layout, header.bigEndian, out.arrays);
            at += e.count * layout.stride;
        } else if (e.name == "face") {
            if (!vertices || e.count == 0) throw NotFast{};
            readFaces(at, left, e.count, faceLayout(e), header.bigEndian, std::uint32_t(out.arrays.positions.size()), out);
            return out;  // the reader stops after the faces
        } else {
            std::uint64_t stride = 0;
            for (const Property& p : e.properties) {
                if (p.list) throw NotFast{};
                stride += sizeOf(p.type);
            }
            if (e.count * stride > left) throw NotFast{};
            at += e.count * stride;
        }
    }
    throw NotFast{};  // no face element
}

}  // namespace

std::optional<FastMeshArrays> readBinaryPlyFast(const char* data, std::size_t size) {
    try {
        return readPly(data, size);
    } catch (const NotFast&) {
        return std::nullopt;
    }
}

}  // namespace celray
