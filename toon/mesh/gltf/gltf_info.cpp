// The glTF part of `celray info`: what the file holds besides triangles, one line per item. Names
// come from the file: each is escaped and cut as error messages quote input, so an escape
// sequence in a material name cannot reach the terminal (or retitle its window).
#include <cstdio>

#include <celray/error.hpp>
#include <celray/lights.hpp>
#include <celray/mesh_info.hpp>
#include "toon/mesh/gltf/gltf_content.hpp"
#include "toon/mesh/mesh_file_contents.hpp"

namespace celray {

namespace {

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

std::string triple(const glm::vec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

}  // namespace

MeshFileContents describeMeshFileContents(const std::string& path) {
    MeshFileContents out;
    if (!isGltfFile(path)) return out;
    const GltfContent content = readGltfContent(path);
    std::vector<std::size_t> uses(content.meshes.size(), 0);
    for (const GltfInstance& i : content.instances) ++uses[i.mesh];
    for (std::size_t m = 0; m < content.summaries.size(); ++m) {
        const GltfMeshSummary& s = content.summaries[m];
        std::string line = echoed(s.name) + ": " + std::to_string(s.primitives) + " primitives, " + std::to_string(s.triangles) + " triangles";
        if (s.triangles > 0) line += s.normals ? ", normals from the file" : ", flat normals (some primitive has no NORMAL)";
        if (s.texcoords) line += ", texture coordinates";
        line += ", placed by " + std::to_string(uses[m]) + " nodes";
        out.meshes.push_back(printable(line));
    }
    for (std::size_t k = 0; k < content.materials.size(); ++k) {
        std::string line = echoed(content.materialNames[k]) + ": diffuse " + triple(content.materials[k].diffuseColor);
        if (content.materials[k].emissionColor != glm::vec3(0.0f)) line += ", emission " + triple(content.materials[k].emissionColor);
        if (!content.materialNotes[k].empty()) line += "; " + content.materialNotes[k];
        out.materials.push_back(printable(line));
    }
    for (const GltfCamera& c : content.cameras) {
        const glm::vec3 eye(c.world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        const std::string projection = c.orthographic ? "orthographic, ymag " + number(c.ymag) : "perspective, yfov " + number(c.yfovDegrees) + " degrees";
        out.cameras.push_back(printable(echoed(c.name) + ": " + projection + ", znear " + number(c.znear) +
                              (c.zfar > 0.0f ? ", zfar " + number(c.zfar) : std::string(", infinite")) + ", at " + triple(eye)));
    }
    for (std::size_t k = 0; k < content.lights.size(); ++k) {
        const GltfLight& l = content.lights[k];
        const glm::vec3 at(l.world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        out.lights.push_back(printable(echoed(l.name) + ": " + echoed(l.type) + ", colour " + triple(l.color) + ", at " + triple(at) +
                             (k == 0 ? " (used)" : k < std::size_t(kMaxLights) ? " (used, a fill light)" : " (ignored: celray draws 8 lights)")));
    }
    for (std::size_t k = 0; k < content.rig.animations.size(); ++k) {
        const GltfAnimation& a = content.rig.animations[k];
        bool paths[3] = {false, false, false}, kinds[3] = {false, false, false};
        for (const GltfChannel& c : a.channels) paths[int(c.path)] = true, kinds[int(c.interpolation)] = true;
        static const char* pathNames[] = {"translation", "rotation", "scale"};
        static const char* kindNames[] = {"STEP", "LINEAR", "CUBICSPLINE"};
        std::string what, how;
        for (int i = 0; i < 3; ++i) {
            if (paths[i]) what += (what.empty() ? "" : ", ") + std::string(pathNames[i]);
            if (kinds[i]) how += (how.empty() ? "" : ", ") + std::string(kindNames[i]);
        }
        std::string line = echoed(a.name) + ": " + number(a.duration) + " s, " + std::to_string(a.channels.size()) + " channels";
        if (!what.empty()) line += " (" + what + "), " + how;
        if (k == 0) line += " (played by default)";
        out.animations.push_back(printable(line));
    }
    for (const std::string& what : content.ignored) out.ignored.push_back(printable(what));
    return out;
}

}  // namespace celray
