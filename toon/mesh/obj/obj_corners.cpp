#include "toon/mesh/obj/obj_corners.hpp"

#include <unordered_map>

#include "toon/mesh/repair/vertex_normals.hpp"

namespace celray {

namespace {

struct CornerKey {
    std::uint32_t position, texcoord, normal;
    bool operator==(const CornerKey& o) const { return position == o.position && texcoord == o.texcoord && normal == o.normal; }
};

struct CornerKeyHash {
    std::size_t operator()(const CornerKey& k) const {
        std::uint64_t h = (std::uint64_t(k.position) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(k.texcoord) << 21) ^ k.normal;
        return std::size_t(h ^ (h >> 29));
    }
};

}  // namespace

void compactObjTriangles(ObjParsed& parsed) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < parsed.triangles.size(); ++i) {
        if (parsed.triangles[i].x == kObjNone) continue;
        parsed.triangles[kept] = parsed.triangles[i];
        if (!parsed.groupOfTriangle.empty()) parsed.groupOfTriangle[kept] = parsed.groupOfTriangle[i];
        ++kept;
    }
    parsed.triangles.resize(kept);
    if (!parsed.groupOfTriangle.empty()) parsed.groupOfTriangle.resize(kept);
}

ObjVertices resolveObjVertices(ObjParsed& parsed) {
    ObjVertices out;
    if (parsed.cornersArePositions || (!parsed.useTexcoords && !parsed.useNormals)) {
        // Positions as the file lists them, unused ones included (as OpenMesh's reader kept them).
        if (!parsed.cornersArePositions)
            for (glm::uvec3& t : parsed.triangles)
                t = glm::uvec3(parsed.corners[t.x].position, parsed.corners[t.y].position, parsed.corners[t.z].position);
        out.positions = std::move(parsed.positions);
        out.triangles = std::move(parsed.triangles);
        return out;
    }
    const std::size_t positionCount = parsed.positions.size();
    const auto texcoordOf = [&](const ObjCorner& c) { return parsed.useTexcoords ? c.texcoord : kObjNone; };
    const auto normalOf = [&](const ObjCorner& c) { return parsed.useNormals ? c.normal : kObjNone; };
    // A position's first corner in file order keeps the position's own number, so a mesh whose
    // corners agree at every position gets exactly the file's vertex numbering.
    std::vector<ObjCorner> owner(positionCount);
    std::vector<unsigned char> owned(positionCount, 0);
    std::vector<std::uint32_t> positionOfVertex;  // for vertices past positionCount
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> extra;
    std::vector<std::uint32_t> vertexOfCorner(parsed.corners.size(), kObjNone);
    std::vector<ObjCorner> extraCorners;
    for (std::size_t c = 0; c < parsed.corners.size(); ++c) {
        const ObjCorner& corner = parsed.corners[c];
        const std::uint32_t p = corner.position;
        if (p == kObjNone) continue;
        const std::uint32_t t = texcoordOf(corner), n = normalOf(corner);
        if (!owned[p]) {
            owned[p] = 1;
            owner[p] = ObjCorner{p, t, n};
            vertexOfCorner[c] = p;
            continue;
        }
        if (owner[p].texcoord == t && owner[p].normal == n) {
            vertexOfCorner[c] = p;
            continue;
        }
        const auto inserted = extra.emplace(CornerKey{p, t, n}, std::uint32_t(positionCount + extraCorners.size()));
        if (inserted.second) extraCorners.push_back(ObjCorner{p, t, n});
        vertexOfCorner[c] = inserted.first->second;
    }
    const std::size_t vertexCount = positionCount + extraCorners.size();
    out.positions.resize(vertexCount);
    std::copy(parsed.positions.begin(), parsed.positions.end(), out.positions.begin());
    for (std::size_t i = 0; i < extraCorners.size(); ++i) out.positions[positionCount + i] = parsed.positions[extraCorners[i].position];
    // A vertex no face uses gets a harmless unit normal and (0, 0): nothing samples it.
    const auto cornerOfVertex = [&](std::size_t v) -> const ObjCorner* {
        if (v >= positionCount) return &extraCorners[v - positionCount];
        return owned[v] ? &owner[v] : nullptr;
    };
    if (parsed.useTexcoords) {
        out.texcoords.assign(vertexCount, glm::vec2(0.0f));
        for (std::size_t v = 0; v < vertexCount; ++v) {
            const ObjCorner* c = cornerOfVertex(v);
            if (c && c->texcoord != kObjNone) out.texcoords[v] = parsed.texcoords[c->texcoord];
        }
    }
    if (parsed.useNormals) {
        out.normals.assign(vertexCount, glm::vec3(0.0f, 0.0f, 1.0f));
        for (std::size_t v = 0; v < vertexCount; ++v) {
            const ObjCorner* c = cornerOfVertex(v);
            if (c) out.normals[v] = parsed.normals[c->normal];
        }
    }
    if (!extraCorners.empty()) {
        out.positionOfVertex.resize(vertexCount);
        for (std::size_t v = 0; v < vertexCount; ++v)
            out.positionOfVertex[v] = v < positionCount ? std::uint32_t(v) : extraCorners[v - positionCount].position;
    }
    out.triangles.resize(parsed.triangles.size());
    for (std::size_t i = 0; i < parsed.triangles.size(); ++i) {
        const glm::uvec3 t = parsed.triangles[i];
        out.triangles[i] = glm::uvec3(vertexOfCorner[t.x], vertexOfCorner[t.y], vertexOfCorner[t.z]);
    }
    if (!parsed.useNormals && !extraCorners.empty()) {
        // Split by texture coordinates alone: the normals of the surface as if it were not split,
        // so a texture seam does not show as a crease.
        std::vector<glm::uvec3> byPosition(parsed.triangles.size());
        for (std::size_t i = 0; i < parsed.triangles.size(); ++i) {
            const glm::uvec3 t = parsed.triangles[i];
            byPosition[i] = glm::uvec3(parsed.corners[t.x].position, parsed.corners[t.y].position, parsed.corners[t.z].position);
        }
        const std::vector<glm::vec3> positionNormals = computeVertexNormals(parsed.positions, byPosition);
        out.normals.resize(vertexCount);
        for (std::size_t v = 0; v < vertexCount; ++v)
            out.normals[v] = positionNormals[v < positionCount ? v : extraCorners[v - positionCount].position];
        out.normalsComputed = true;
    }
    return out;
}

void assignObjSlots(const ObjParsed& parsed, std::vector<std::uint32_t>& slots, std::vector<std::string>& names) {
    slots.clear();
    names.clear();
    if (parsed.usemtlNames.empty()) return;
    std::unordered_map<std::string, std::uint32_t> slotOfName;
    // Slot per group, found once per group rather than once per triangle.
    std::vector<std::uint32_t> slotOfGroup(parsed.usemtlNames.size() + 1, kObjNone);
    slots.resize(parsed.groupOfTriangle.size());
    for (std::size_t i = 0; i < parsed.groupOfTriangle.size(); ++i) {
        const std::uint32_t group = parsed.groupOfTriangle[i];
        const std::size_t g = group == kObjNone ? 0 : std::size_t(group) + 1;
        if (slotOfGroup[g] == kObjNone) {
            const std::string& name = g == 0 ? std::string() : parsed.usemtlNames[g - 1];
            const auto it = slotOfName.emplace(name, std::uint32_t(names.size()));
            if (it.second) names.push_back(name);
            slotOfGroup[g] = it.first->second;
        }
        slots[i] = slotOfGroup[g];
    }
}

}  // namespace celray
