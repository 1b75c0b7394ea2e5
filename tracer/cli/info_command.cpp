#include "tracer/cli/commands.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "toon/base/timing.hpp"
#include "toon/mesh/mesh_file_contents.hpp"
#include "tracer/cli/command_support.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/usage_error.hpp"
#include <celray/mesh_info.hpp>
#include <celray/mesh_loader.hpp>

namespace celray::cli {

namespace {

struct InfoArguments {
    std::string mesh;
    float creaseAngle = kDefaultCreaseAngleDegrees;
    bool json = false;
    bool verbose = false;
    bool weld = false;
    std::optional<float> smoothAngle;
};

// Shortest text that reads back as the same float or double (no "8.0000000001" noise for 8).
std::string number(double value) {
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    return text;
}

std::string point(const glm::vec3& p) { return number(p.x) + " " + number(p.y) + " " + number(p.z); }

void printSection(const char* title, const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    std::printf("%-20s%zu\n", title, lines.size());
    for (const std::string& line : lines) std::printf("  %s\n", line.c_str());
}

void printContents(const MeshFileContents& c) {
    printSection("meshes", c.meshes);
    printSection("materials", c.materials);
    printSection("cameras", c.cameras);
    printSection("lights", c.lights);
    printSection("animations", c.animations);
    printSection("ignored", c.ignored);
}

std::string colour(const glm::vec3& c) { return number(c.r) + " " + number(c.g) + " " + number(c.b); }

// The slot's name as the file gives it ("" for faces before any usemtl, or a file without names).
std::string slotName(const TriangleMesh& mesh, std::size_t slot) {
    if (slot < mesh.materialNames.size() && !mesh.materialNames[slot].empty()) return mesh.materialNames[slot];
    return "(slot " + std::to_string(slot) + ")";
}

void printText(const std::string& file, const MeshInfo& info, const TriangleMesh& mesh) {
    std::printf("file                %s\n", file.c_str());
    std::printf("vertices            %zu as stored, %zu welded by position\n", info.vertices, info.weldedVertices);
    std::printf("triangles           %zu\n", info.triangles);
    std::printf("edges               %zu\n", info.edges);
    std::printf("border edges        %zu\n", info.borderEdges);
    std::printf("non-manifold edges  %zu\n", info.nonManifoldEdges);
    std::printf("crease edges        %zu (face normals more than %s degrees apart)\n", info.creaseEdges,
                number(info.creaseAngleDegrees).c_str());
    std::printf("winding flips       %zu edges\n", info.windingFlipEdges);
    std::printf("closed              %s\n", info.closed ? "yes" : "no");
    std::printf("signed volume       %s%s\n", number(info.signedVolume).c_str(), info.closed ? "" : " (not closed: not a volume)");
    std::printf("bounds              %s to %s\n", point(info.boundsMin).c_str(), point(info.boundsMax).c_str());
    std::printf("texture coordinates %s\n", mesh.texcoords.empty() ? "no" : "yes");
    if (isGltfFile(file)) return;  // printContents lists a glTF file's materials, with more about them
    std::printf("materials           %zu%s\n", mesh.fileMaterials.size(), mesh.fileMaterials.empty() ? " (the scene's material is used)" : "");
    for (std::size_t slot = 0; slot < mesh.fileMaterials.size(); ++slot) {
        const Material& m = mesh.fileMaterials[slot];
        std::printf("  %zu %s: Kd %s%s%s\n", slot, slotName(mesh, slot).c_str(), colour(m.diffuseColor).c_str(),
                    m.diffuseTexture.empty() ? "" : ", texture ", m.diffuseTexture.path.c_str());
    }
}

void printJson(const std::string& file, const MeshInfo& info, const TriangleMesh& mesh, const MeshFileContents& c) {
    auto vec = [](const glm::vec3& p) { return nlohmann::ordered_json::array({p.x, p.y, p.z}); };
    nlohmann::ordered_json materials = nlohmann::ordered_json::array();
    for (std::size_t slot = 0; slot < mesh.fileMaterials.size(); ++slot) {
        const Material& m = mesh.fileMaterials[slot];
        materials.push_back({{"name", slot < mesh.materialNames.size() ? mesh.materialNames[slot] : std::string()},
                             {"diffuseColor", vec(m.diffuseColor)},
                             {"texture", m.diffuseTexture.path}});
    }
    // In the order the text lists them.
    const nlohmann::ordered_json out = {
        {"file", file},
        {"vertices", info.vertices},
        {"weldedVertices", info.weldedVertices},
        {"triangles", info.triangles},
        {"edges", info.edges},
        {"borderEdges", info.borderEdges},
        {"nonManifoldEdges", info.nonManifoldEdges},
        {"creaseEdges", info.creaseEdges},
        {"creaseAngle", info.creaseAngleDegrees},
        {"windingFlipEdges", info.windingFlipEdges},
        {"closed", info.closed},
        {"signedVolume", info.signedVolume},
        {"bounds", {{"min", vec(info.boundsMin)}, {"max", vec(info.boundsMax)}}},
        {"textureCoordinates", !mesh.texcoords.empty()},
        {"materials", materials},
    };
    nlohmann::ordered_json whole = out;
    if (isGltfFile(file)) {
        whole["meshes"] = c.meshes;
        whole["materials"] = c.materials;
        whole["cameras"] = c.cameras;
        whole["animations"] = c.animations;
        whole["lights"] = c.lights;
        whole["ignored"] = c.ignored;
    }
    std::printf("%s\n", whole.dump(2).c_str());
}

int runInfo(const InfoArguments& args) {
    // NaN passes any range check, so the test is written to fail for it.
    if (!(args.creaseAngle >= 0.0f && args.creaseAngle <= 180.0f))
        throw UsageError("--crease-angle " + number(args.creaseAngle) + ": expected degrees from 0 to 180");
    checkSmoothAngle(args.smoothAngle);
    StageTimer timer;
    MeshLoadOptions options;
    options.weld = args.weld;
    options.smoothAngle = args.smoothAngle;
    const LoadedMesh loaded = loadMesh(args.mesh, options);
    timer.add("load", loaded.readSeconds);
    timer.add("normals", loaded.normalSeconds);
    printWarnings(loaded.warnings);
    const auto start = std::chrono::steady_clock::now();
    const MeshInfo info = describeMesh(*loaded.mesh, args.creaseAngle);
    timer.add("topology", secondsSince(start));
    const MeshFileContents contents = describeMeshFileContents(args.mesh);
    if (args.json) {
        printJson(args.mesh, info, *loaded.mesh, contents);
    } else {
        printText(args.mesh, info, *loaded.mesh);
        printContents(contents);
    }
    std::fflush(stdout);
    timer.print(args.verbose);
    return 0;
}

}  // namespace

void addInfoCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<InfoArguments>();
    CLI::App* command = app.add_subcommand(
        "info", "print a mesh file's vertices, triangles, border, non-manifold and crease edges, closedness, volume, bounds, texture coordinates and materials (for glTF also its meshes, cameras, lights, animations and what is ignored)");
    command->add_option("mesh", args->mesh, "mesh file (.obj .ply .off .stl .gltf .glb)")->required();
    command->add_option("--crease-angle", args->creaseAngle,
                        "an edge is a crease where its two face normals differ by more than this, in degrees (default 30)");
    addNormalArguments(*command, args->weld, args->smoothAngle);
    command->add_flag("--json", args->json, "print the same as one JSON object");
    command->add_flag("-v,--verbose", args->verbose, "time per stage on stderr");
    command->callback([args, &exitCode] { exitCode = runInfo(*args); });
}

}  // namespace celray::cli
