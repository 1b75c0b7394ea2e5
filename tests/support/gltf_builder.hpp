#pragma once
// glTF files written by the tests: a JSON document and one binary buffer, saved as a .gltf with
// the buffer as a base64 data URI, or as a .glb. Small and explicit, so each test states the
// accessors, nodes and materials it needs.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace celray::testing {

class GltfBuilder {
public:
    GltfBuilder();
    nlohmann::json doc;  // asset, buffers, bufferViews, accessors filled as data is added; the rest is the test's

    // Each appends its data to the buffer (4-byte aligned), with a buffer view and an accessor,
    // and returns the accessor's index.
    int positions(const std::vector<glm::vec3>& values);
    int vec3s(const std::vector<glm::vec3>& values);
    int vec2s(const std::vector<glm::vec2>& values);
    int scalars(const std::vector<float>& values);  // FLOAT SCALAR (animation key times)
    int vec4s(const std::vector<glm::vec4>& values);
    int indices(const std::vector<std::uint32_t>& values);  // UNSIGNED_INT
    int indices16(const std::vector<std::uint16_t>& values);
    // Raw bytes as a buffer view; returns the view's index.
    int bytesView(const std::string& bytes);

    // A mesh with one primitive of the given attributes (name -> accessor), optional indices,
    // material and mode; returns the mesh index.
    int mesh(const nlohmann::json& attributes, int indices = -1, int material = -1, int mode = 4);
    int node(const nlohmann::json& node);  // appended to "nodes"; returns its index
    int material(const glm::vec3& baseColor, const nlohmann::json& extra = nlohmann::json::object());
    // A scene of the given root nodes, made the default.
    void scene(const std::vector<int>& roots);

    std::string gltfText() const;  // buffer as a data URI
    std::string glb() const;
    void writeGltf(const std::string& path) const;
    void writeGlb(const std::string& path) const;

    std::string buffer;

private:
    int append(const void* data, std::size_t bytes, int componentType, const char* type, std::size_t count, bool withMinMax,
               const std::vector<glm::vec3>* points);
};

std::string base64(const std::string& bytes);

}  // namespace celray::testing
