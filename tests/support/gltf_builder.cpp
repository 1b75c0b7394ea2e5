#include "tests/support/gltf_builder.hpp"

#include <cstring>
#include <fstream>

namespace celray::testing {

std::string base64(const std::string& bytes) {
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
        for (int k = 3; k >= 0; --k) out += alphabet[(v >> (6 * k)) & 63];
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = (unsigned char)bytes[i] << 16;
        out += alphabet[(v >> 18) & 63], out += alphabet[(v >> 12) & 63], out += "==";
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
        out += alphabet[(v >> 18) & 63], out += alphabet[(v >> 12) & 63], out += alphabet[(v >> 6) & 63], out += "=";
    }
    return out;
}

GltfBuilder::GltfBuilder() {
    doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", nlohmann::json::array()}, {"accessors", nlohmann::json::array()}};
}

int GltfBuilder::bytesView(const std::string& bytes) {
    while (buffer.size() % 4) buffer += '\0';
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", buffer.size()}, {"byteLength", bytes.size()}});
    buffer += bytes;
    return int(doc["bufferViews"].size() - 1);
}

int GltfBuilder::append(const void* data, std::size_t bytes, int componentType, const char* type, std::size_t count, bool withMinMax,
                        const std::vector<glm::vec3>* points) {
    const int view = bytesView(std::string(static_cast<const char*>(data), bytes));
    nlohmann::json accessor = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (withMinMax && points && !points->empty()) {
        glm::vec3 lo = points->front(), hi = points->front();
        for (const glm::vec3& p : *points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        accessor["min"] = {lo.x, lo.y, lo.z};
        accessor["max"] = {hi.x, hi.y, hi.z};
    }
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size() - 1);
}

int GltfBuilder::positions(const std::vector<glm::vec3>& v) { return append(v.data(), v.size() * 12, 5126, "VEC3", v.size(), true, &v); }
int GltfBuilder::vec3s(const std::vector<glm::vec3>& v) { return append(v.data(), v.size() * 12, 5126, "VEC3", v.size(), false, nullptr); }
int GltfBuilder::vec2s(const std::vector<glm::vec2>& v) { return append(v.data(), v.size() * 8, 5126, "VEC2", v.size(), false, nullptr); }
int GltfBuilder::scalars(const std::vector<float>& v) { return append(v.data(), v.size() * 4, 5126, "SCALAR", v.size(), false, nullptr); }
int GltfBuilder::vec4s(const std::vector<glm::vec4>& v) { return append(v.data(), v.size() * 16, 5126, "VEC4", v.size(), false, nullptr); }
int GltfBuilder::indices(const std::vector<std::uint32_t>& v) { return append(v.data(), v.size() * 4, 5125, "SCALAR", v.size(), false, nullptr); }
int GltfBuilder::indices16(const std::vector<std::uint16_t>& v) { return append(v.data(), v.size() * 2, 5123, "SCALAR", v.size(), false, nullptr); }

int GltfBuilder::mesh(const nlohmann::json& attributes, int indices, int material, int mode) {
    nlohmann::json primitive = {{"attributes", attributes}, {"mode", mode}};
    if (indices >= 0) primitive["indices"] = indices;
    if (material >= 0) primitive["material"] = material;
    doc["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    return int(doc["meshes"].size() - 1);
}

int GltfBuilder::node(const nlohmann::json& n) {
    doc["nodes"].push_back(n);
    return int(doc["nodes"].size() - 1);
}

int GltfBuilder::material(const glm::vec3& c, const nlohmann::json& extra) {
    nlohmann::json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {c.x, c.y, c.z, 1.0}}}}};
    m.update(extra);
    doc["materials"].push_back(m);
    return int(doc["materials"].size() - 1);
}

void GltfBuilder::scene(const std::vector<int>& roots) {
    doc["scenes"].push_back({{"nodes", roots}});
    doc["scene"] = doc["scenes"].size() - 1;
}

std::string GltfBuilder::gltfText() const {
    nlohmann::json d = doc;
    d["buffers"] = {{{"byteLength", buffer.size()}, {"uri", "data:application/octet-stream;base64," + base64(buffer)}}};
    return d.dump(1);
}

std::string GltfBuilder::glb() const {
    nlohmann::json d = doc;
    d["buffers"] = {{{"byteLength", buffer.size()}}};
    std::string json = d.dump();
    while (json.size() % 4) json += ' ';
    std::string bin = buffer;
    while (bin.size() % 4) bin += '\0';
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::uint32_t total = 12 + 8 + std::uint32_t(json.size()) + 8 + std::uint32_t(bin.size());
    return "glTF" + u32(2) + u32(total) + u32(std::uint32_t(json.size())) + "JSON" + json + u32(std::uint32_t(bin.size())) + "BIN" +
           std::string(1, '\0') + bin;
}

void GltfBuilder::writeGltf(const std::string& path) const {
    std::ofstream(path, std::ios::binary) << gltfText();
}

void GltfBuilder::writeGlb(const std::string& path) const {
    std::ofstream(path, std::ios::binary) << glb();
}

}  // namespace celray::testing
