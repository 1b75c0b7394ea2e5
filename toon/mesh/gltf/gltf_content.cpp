// A parsed glTF model to what celray draws: extensions checked, meshes read, nodes walked.
#include "toon/mesh/gltf/gltf_content.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <celray/error.hpp>

namespace celray {

namespace {

// Extensions whose absence from celray changes nothing a file may require: the lights are read,
// quantized attributes are converted by the accessor reader, the rest only refine shading
// celray's toon model does not do.
const std::set<std::string> kHandledRequired = {"KHR_lights_punctual", "KHR_mesh_quantization", "KHR_materials_emissive_strength",
                                                "KHR_materials_unlit"};

std::string nodeName(const tinygltf::Model& model, int index) {
    const std::string& n = model.nodes[std::size_t(index)].name;
    return n.empty() ? "node " + std::to_string(index) : "node \"" + n + "\"";
}

// A node in messages about the hierarchy, by its index (what a user finds in the file) and name.
std::string nodeLabel(const tinygltf::Model& model, int index) {
    const std::string& n = model.nodes[std::size_t(index)].name;
    return "node " + std::to_string(index) + (n.empty() ? "" : " (\"" + echoed(n) + "\")");
}

std::string bottomRowText(const glm::mat4& m) {
    std::ostringstream out;
    out << m[0][3] << " " << m[1][3] << " " << m[2][3] << " " << m[3][3];
    return out.str();
}

void checkExtensions(const tinygltf::Model& model, const std::string& name, GltfContent& out) {
    for (const std::string& e : model.extensionsRequired)
        if (!kHandledRequired.count(e)) {
            const std::string what = e == "KHR_draco_mesh_compression" ? " (Draco-compressed meshes)"
                                     : e == "KHR_texture_basisu"       ? " (KTX2/Basis textures)"
                                     : e == "EXT_meshopt_compression"  ? " (meshopt-compressed buffers)"
                                                                       : "";
            throw fileError(name, "requires the glTF extension " + echoed(e) + what + ", which celray does not support");
        }
    for (const std::string& e : model.extensionsUsed)
        if (e != "KHR_lights_punctual" && e != "KHR_mesh_quantization") out.ignored.push_back("extension " + echoed(e));
    if (!model.skins.empty()) out.ignored.push_back(std::to_string(model.skins.size()) + " skins (meshes drawn in their bind pose)");
    std::size_t morphed = 0;
    for (const tinygltf::Mesh& mesh : model.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives) morphed += p.targets.empty() ? 0 : 1;
    if (morphed > 0) out.ignored.push_back(std::to_string(morphed) + " primitives with morph targets (the base shape is drawn)");
    for (const std::string& what : out.ignored) out.warnings.push_back(name + ": ignored: " + what);
}

void readMeshes(const tinygltf::Model& model, const std::string& name, GltfContent& out) {
    const auto defaultSlot = std::uint32_t(model.materials.size());
    bool defaultUsed = false;
    std::size_t skipped = 0;
    std::set<int> skippedModes;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& mesh = model.meshes[m];
        MeshArrays part;
        GltfMeshSummary summary;
        summary.name = mesh.name.empty() ? "mesh " + std::to_string(m) : mesh.name;
        summary.primitives = mesh.primitives.size();
        summary.normals = true;
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = mesh.primitives[p];
            const bool known = primitive.material >= 0 && std::size_t(primitive.material) < model.materials.size();
            if (primitive.material >= 0 && !known)
                throw fileError(name, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " names material " +
                                          std::to_string(primitive.material) + ", but the file has " + std::to_string(model.materials.size()));
            if (primitive.extensions.count("KHR_draco_mesh_compression"))
                throw fileError(name, "mesh " + std::to_string(m) + " is Draco-compressed (KHR_draco_mesh_compression), which celray does not read");
            const std::uint32_t slot = known ? std::uint32_t(primitive.material) : defaultSlot;
            try {
                if (!appendGltfPrimitive(model, primitive, slot, part, summary)) {
                    ++skipped;
                    skippedModes.insert(primitive.mode);
                    continue;
                }
            } catch (const GltfFault& e) {
                throw fileError(name, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + ": " + e.what());
            }
            defaultUsed = defaultUsed || !known;
        }
        out.meshes.push_back(std::move(part));
        out.summaries.push_back(summary);
    }
    if (defaultUsed) {
        out.materials.emplace_back();  // glTF's default material: plain white
        out.materials.back().diffuseColor = glm::vec3(1.0f);
        out.materials.back().ambientColor = glm::vec3(0.125f);
        out.materialNames.push_back("default");
        out.materialNotes.push_back("glTF's default material, for primitives without one");
    }
    for (MeshArrays& part : out.meshes) {
        if (part.triangles.empty()) continue;
        part.fileMaterials = out.materials;
        part.materialNames = out.materialNames;
    }
    if (skipped > 0) {
        static const char* modeNames[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
        std::string modes;
        for (const int mode : skippedModes) modes += (modes.empty() ? "" : ", ") + std::string(mode >= 0 && mode < 4 ? modeNames[mode] : "unknown mode " + std::to_string(mode));
        out.warnings.push_back(name + ": skipped " + std::to_string(skipped) + " primitives of mode " + modes + " (celray draws triangles only)");
        out.ignored.push_back(std::to_string(skipped) + " primitives of mode " + modes);
    }
}

// The scene to draw: the file's default scene, else scene 0, else every root node.
std::vector<int> rootNodes(const tinygltf::Model& model) {
    if (model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size()) return model.scenes[std::size_t(model.defaultScene)].nodes;
    if (!model.scenes.empty()) return model.scenes[0].nodes;
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const tinygltf::Node& node : model.nodes)
        for (const int child : node.children)
            if (child >= 0 && std::size_t(child) < isChild.size()) isChild[std::size_t(child)] = true;
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        if (!isChild[i]) roots.push_back(int(i));
    return roots;
}

// The file has no scene, so every root node is drawn; a node on a cycle is no root's descendant
// and would vanish without a word ("no node has a mesh" when all of them are on it). One node of
// the first cycle, or -1. Iterative, so a chain of a million nodes does not exhaust the stack.
int nodeOnACycle(const tinygltf::Model& model) {
    enum : char { kUnseen, kOnPath, kDone };
    std::vector<char> state(model.nodes.size(), kUnseen);
    std::vector<std::pair<int, std::size_t>> path;  // node, next child to follow
    for (std::size_t start = 0; start < model.nodes.size(); ++start) {
        if (state[start] != kUnseen) continue;
        path.emplace_back(int(start), 0);
        state[start] = kOnPath;
        while (!path.empty()) {
            auto& [node, next] = path.back();
            const std::vector<int>& children = model.nodes[std::size_t(node)].children;
            if (next == children.size()) {
                state[std::size_t(node)] = kDone;
                path.pop_back();
                continue;
            }
            const int child = children[next++];
            if (child < 0 || std::size_t(child) >= model.nodes.size()) continue;  // the walk names it
            if (state[std::size_t(child)] == kOnPath) return child;
            if (state[std::size_t(child)] == kUnseen) {
                state[std::size_t(child)] = kOnPath;
                path.emplace_back(child, 0);
            }
        }
    }
    return -1;
}

int punctualLight(const tinygltf::Node& node) {
    const auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return -1;
    const tinygltf::Value& light = it->second.Get("light");
    return light.IsNumber() ? int(light.GetNumberAsDouble()) : -1;
}

struct NodeWalk {
    const tinygltf::Model& model;
    const std::string& name;
    GltfContent& out;
    std::vector<char> onPath;
    std::size_t visits = 0;

    void visit(int index, const glm::mat4& parent, int depth, int parentVisit) {
        if (index < 0 || std::size_t(index) >= model.nodes.size())
            throw fileError(name, "a scene or node names node " + std::to_string(index) + ", but the file has " + std::to_string(model.nodes.size()));
        if (onPath[std::size_t(index)]) throw fileError(name, nodeLabel(model, index) + " is its own ancestor (the node hierarchy has a cycle)");
        // A node reachable along many paths would be drawn once per path: bound the work a small
        // file can ask for.
        if (++visits > 4 * model.nodes.size() + 1024 || depth > 1024)
            throw fileError(name, "the node hierarchy reaches nodes along too many paths (each node should have one parent)");
        const tinygltf::Node& node = model.nodes[std::size_t(index)];
        const glm::mat4 world = parent * gltfLocalMatrix(out.rig.rests[std::size_t(index)]);
        const std::size_t visitIndex = out.rig.visits.size();
        out.rig.visits.push_back({index, parentVisit});
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model.meshes.size())
                throw fileError(name, nodeLabel(model, index) + " names mesh " + std::to_string(node.mesh) + ", but the file has " + std::to_string(model.meshes.size()));
            // glTF allows only affine node matrices; the tracer ignores the bottom row and the
            // raster divides by it, so the same file would draw two pictures. Refused here, for the
            // file as a scene and as a scene object's mesh alike.
            if (world[0][3] != 0.0f || world[1][3] != 0.0f || world[2][3] != 0.0f || world[3][3] != 1.0f)
                throw fileError(name, nodeLabel(model, index) + ": the transform is not affine (its bottom row is " + bottomRowText(world) +
                                          "; celray draws affine transforms only, whose bottom row is 0 0 0 1)");
            // Relative to the columns' lengths, as a scene file's model matrix is judged.
            const glm::dmat3 linear(world);
            const double det = glm::determinant(linear);
            const double size = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
            if (std::isfinite(det) && std::fabs(det) > 1e-9 * size)
                out.instances.push_back({std::size_t(node.mesh), world, nodeName(model, index), visitIndex});
            else
                out.warnings.push_back(echoed(name) + ": " + nodeLabel(model, index) + " has a singular or non-finite transform; its mesh is not drawn");
        }
        if (node.camera >= 0 && std::size_t(node.camera) < model.cameras.size()) {
            const tinygltf::Camera& c = model.cameras[std::size_t(node.camera)];
            const std::string cameraName = c.name.empty() ? "camera " + std::to_string(node.camera) : c.name;
            if (c.type == "perspective") {
                GltfCamera camera;
                camera.name = cameraName;
                camera.world = world;
                camera.visit = visitIndex;
                camera.yfovDegrees = float(c.perspective.yfov * 180.0 / 3.14159265358979323846);
                camera.znear = float(c.perspective.znear);
                camera.zfar = float(c.perspective.zfar);
                out.cameras.push_back(camera);
            } else if (c.type == "orthographic" && c.orthographic.ymag > 0.0 && c.orthographic.zfar > c.orthographic.znear) {
                GltfCamera camera;
                camera.name = cameraName;
                camera.world = world;
                camera.visit = visitIndex;
                camera.orthographic = true;
                camera.ymag = float(c.orthographic.ymag);
                camera.znear = float(c.orthographic.znear);
                camera.zfar = float(c.orthographic.zfar);
                out.cameras.push_back(camera);
            } else {
                out.warnings.push_back(echoed(name) + ": ignored: " + echoed(c.type) + " camera \"" + echoed(cameraName) +
                                       "\" (celray draws perspective cameras and orthographic ones with ymag > 0 and zfar > znear)");
                out.ignored.push_back(echoed(c.type) + " camera \"" + echoed(cameraName) + "\"");
            }
        }
        const int light = punctualLight(node);
        if (light >= 0 && std::size_t(light) < model.lights.size()) {
            const tinygltf::Light& l = model.lights[std::size_t(light)];
            GltfLight g;
            g.name = l.name.empty() ? "light " + std::to_string(light) : l.name;
            g.type = l.type;
            g.world = world;
            g.visit = visitIndex;
            if (l.color.size() == 3) g.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
            // As a scene file's "lights" list refuses it: a negative colour would darken.
            if (!(g.color.r >= 0.0f && g.color.g >= 0.0f && g.color.b >= 0.0f))
                throw fileError(name, "KHR_lights_punctual light " + std::to_string(light) + (l.name.empty() ? "" : " (\"" + echoed(l.name) + "\")") +
                                          ": color components must not be negative");
            g.innerConeAngle = float(l.spot.innerConeAngle);
            g.outerConeAngle = float(l.spot.outerConeAngle);
            out.lights.push_back(g);
        }
        onPath[std::size_t(index)] = 1;
        for (const int child : node.children) visit(child, world, depth + 1, int(visitIndex));
        onPath[std::size_t(index)] = 0;
    }
};

}  // namespace

GltfContent gltfContent(const tinygltf::Model& model, const std::string& name) {
    GltfContent out;
    out.source = name;
    checkExtensions(model, name, out);
    readGltfMaterials(model, name, out);
    readMeshes(model, name, out);
    out.rig.rests = gltfNodeRests(model);
    out.rig.animations = readGltfAnimations(model, name, out.warnings);
    NodeWalk walk{model, name, out, std::vector<char>(model.nodes.size(), 0)};
    if (model.scenes.empty())
        if (const int cyclic = nodeOnACycle(model); cyclic >= 0)
            throw fileError(name, nodeLabel(model, cyclic) + " is its own ancestor (the node hierarchy has a cycle)");
    for (const int root : rootNodes(model)) walk.visit(root, glm::mat4(1.0f), 0, -1);
    std::size_t drawn = 0;
    for (const GltfInstance& instance : out.instances) drawn += out.meshes[instance.mesh].triangles.size();
    if (drawn == 0) {
        if (out.instances.empty()) throw fileError(name, "the scene places no mesh (no node of it has a mesh)");
        throw fileError(name, "has no triangles to draw (celray draws the TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN modes only)");
    }
    return out;
}

GltfContent readGltfContent(const std::string& path) {
    std::vector<std::string> warnings;
    const tinygltf::Model model = readGltfFile(path, warnings);
    GltfContent content = gltfContent(model, path);
    content.warnings.insert(content.warnings.begin(), warnings.begin(), warnings.end());
    return content;
}

std::vector<glm::mat4> gltfVisitWorlds(const GltfRig& rig, const std::vector<glm::mat4>& locals) {
    std::vector<glm::mat4> worlds(rig.visits.size());
    for (std::size_t v = 0; v < rig.visits.size(); ++v) {
        const GltfVisit& visit = rig.visits[v];
        // As the walk composed them: the parent's world (identity at a root) times the local.
        worlds[v] = (visit.parent < 0 ? glm::mat4(1.0f) : worlds[std::size_t(visit.parent)]) * locals[std::size_t(visit.node)];
    }
    return worlds;
}

MeshArrays flattenGltf(const GltfContent& content) {
    MeshArrays out;
    bool texcoords = false;
    for (const GltfInstance& instance : content.instances) texcoords = texcoords || !content.meshes[instance.mesh].texcoords.empty();
    for (const GltfInstance& instance : content.instances) {
        const MeshArrays& part = content.meshes[instance.mesh];
        if (part.triangles.empty()) continue;
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(instance.world)));
        const bool mirrored = glm::determinant(glm::mat3(instance.world)) < 0.0f;
        const auto base = std::uint32_t(out.positions.size());
        for (const glm::vec3& p : part.positions) out.positions.push_back(glm::vec3(instance.world * glm::vec4(p, 1.0f)));
        for (const glm::vec3& n : part.normals) {
            const glm::vec3 m = normalMatrix * n;
            const float length = glm::length(m);
            out.normals.push_back(length > 0.0f ? m / length : n);
        }
        if (texcoords) {
            if (part.texcoords.empty())
                out.texcoords.resize(out.positions.size(), glm::vec2(0.0f));
            else
                out.texcoords.insert(out.texcoords.end(), part.texcoords.begin(), part.texcoords.end());
        }
        // A mirroring transform turns counter-clockwise triangles clockwise: swap two corners.
        for (const glm::uvec3& t : part.triangles) out.triangles.push_back(mirrored ? glm::uvec3(t.x, t.z, t.y) + base : t + base);
        out.materialSlots.insert(out.materialSlots.end(), part.materialSlots.begin(), part.materialSlots.end());
    }
    out.fileMaterials = content.materials;
    out.materialNames = content.materialNames;
    return out;
}

}  // namespace celray
