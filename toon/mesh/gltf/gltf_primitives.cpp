// One glTF mesh primitive to flat triangle arrays.
#include <cmath>

#include "toon/mesh/gltf/gltf_content.hpp"

namespace celray {

namespace {

int attribute(const tinygltf::Primitive& p, const char* name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

// The primitive's corner list cut into triangles by its mode (the spec's rules for strips and
// fans); incomplete trailing corners are dropped.
std::vector<glm::uvec3> triangulate(const std::vector<std::uint32_t>& corners, int mode) {
    std::vector<glm::uvec3> out;
    const std::size_t n = corners.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.reserve(n / 3);
        for (std::size_t i = 0; i + 2 < n; i += 3) out.emplace_back(corners[i], corners[i + 1], corners[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every other triangle swaps its first two corners so all keep the strip's winding.
        for (std::size_t i = 0; i + 2 < n; ++i)
            out.emplace_back(corners[i + (i % 2)], corners[i + 1 - (i % 2)], corners[i + 2]);
    } else {  // fan
        for (std::size_t i = 1; i + 1 < n; ++i) out.emplace_back(corners[0], corners[i], corners[i + 1]);
    }
    return out;
}

std::vector<glm::vec3> asVec3(const std::vector<float>& f) {
    std::vector<glm::vec3> out(f.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    return out;
}

}  // namespace

bool appendGltfPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, std::uint32_t slot, MeshArrays& part,
                         GltfMeshSummary& summary) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) return false;
    const int positionIndex = attribute(primitive, "POSITION");
    if (positionIndex < 0) throw GltfFault("a primitive has no POSITION attribute");
    const std::vector<glm::vec3> positions = asVec3(readFloatAccessor(model, positionIndex, 3));
    std::vector<glm::vec3> normals;
    if (attribute(primitive, "NORMAL") >= 0) {
        normals = asVec3(readFloatAccessor(model, attribute(primitive, "NORMAL"), 3));
        if (normals.size() != positions.size())
            throw GltfFault("a primitive has " + std::to_string(normals.size()) + " normals for " + std::to_string(positions.size()) + " positions");
    }
    std::vector<glm::vec2> texcoords;
    if (attribute(primitive, "TEXCOORD_0") >= 0) {
        const std::vector<float> uv = readFloatAccessor(model, attribute(primitive, "TEXCOORD_0"), 2);
        if (uv.size() / 2 != positions.size())
            throw GltfFault("a primitive has " + std::to_string(uv.size() / 2) + " texture coordinates for " + std::to_string(positions.size()) +
                            " positions");
        texcoords.resize(positions.size());
        // glTF counts v down from the image's top; celray (like OBJ and OpenGL) counts it up.
        for (std::size_t i = 0; i < texcoords.size(); ++i) texcoords[i] = glm::vec2(uv[2 * i], 1.0f - uv[2 * i + 1]);
    }
    std::vector<std::uint32_t> corners;
    if (primitive.indices >= 0) {
        corners = readIndexAccessor(model, primitive.indices);
        for (std::size_t i = 0; i < corners.size(); ++i)
            if (corners[i] >= positions.size())
                throw GltfFault("index " + std::to_string(i) + " of accessor " + std::to_string(primitive.indices) + " is " +
                                std::to_string(corners[i]) + ", past the primitive's " + std::to_string(positions.size()) + " vertices");
    } else {
        corners.resize(positions.size());
        for (std::size_t i = 0; i < corners.size(); ++i) corners[i] = std::uint32_t(i);
    }
    const std::vector<glm::uvec3> triangles = triangulate(corners, mode);

    // Texture coordinates are per vertex of the whole part: a part whose first primitives had none
    // gets zeros for them once one primitive has some.
    const bool partHadTexcoords = !part.texcoords.empty();
    if (!texcoords.empty() && !partHadTexcoords) part.texcoords.assign(part.positions.size(), glm::vec2(0.0f));
    const std::size_t base = part.positions.size();
    if (base + positions.size() + 3 * triangles.size() > (std::size_t(1) << 31)) throw GltfFault("the meshes have more than 2^31 vertices");
    if (!normals.empty()) {
        part.positions.insert(part.positions.end(), positions.begin(), positions.end());
        part.normals.insert(part.normals.end(), normals.begin(), normals.end());
        if (!texcoords.empty())
            part.texcoords.insert(part.texcoords.end(), texcoords.begin(), texcoords.end());
        else if (!part.texcoords.empty())
            part.texcoords.resize(part.positions.size(), glm::vec2(0.0f));
        for (const glm::uvec3& t : triangles) part.triangles.push_back(t + glm::uvec3(std::uint32_t(base)));
    } else {
        // No normals: the spec asks for flat ones, so each triangle gets three vertices of its own.
        for (const glm::uvec3& t : triangles) {
            const glm::vec3 a = positions[t.x], b = positions[t.y], c = positions[t.z];
            const glm::vec3 cross = glm::cross(b - a, c - a);
            const float length = glm::length(cross);
            // A zero-area triangle is dropped by the mesh checks later; any unit normal will do.
            const glm::vec3 n = length > 0.0f && std::isfinite(length) ? cross / length : glm::vec3(0.0f, 0.0f, 1.0f);
            const auto first = std::uint32_t(part.positions.size());
            for (int k = 0; k < 3; ++k) {
                part.positions.push_back(positions[t[k]]);
                part.normals.push_back(n);
                if (!part.texcoords.empty()) part.texcoords.push_back(texcoords.empty() ? glm::vec2(0.0f) : texcoords[t[k]]);
            }
            part.triangles.emplace_back(first, first + 1, first + 2);
        }
        summary.normals = false;
    }
    part.materialSlots.resize(part.triangles.size(), slot);
    if (!texcoords.empty()) summary.texcoords = true;
    summary.triangles += triangles.size();
    return true;
}

}  // namespace celray
