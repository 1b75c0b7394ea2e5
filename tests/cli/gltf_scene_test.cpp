// A glTF file as a bare scene through the command line: the same scene written as JSON (camera,
// light, node transforms, two objects with their colours) and as glTF renders the same image;
// `celray info` lists what the file holds; --camera picks a camera or names the ones there are.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;
using nlohmann::json;

namespace {

// A cube of side 2 around the origin, four vertices and one normal per face, wound outward.
void cubeArrays(std::vector<glm::vec3>& p, std::vector<glm::vec3>& n, std::vector<std::uint32_t>& idx) {
    for (int axis = 0; axis < 3; ++axis)
        for (const float side : {-1.0f, 1.0f}) {
            glm::vec3 normal(0.0f);
            normal[axis] = side;
            const glm::vec3 u = glm::vec3(normal.y, normal.z, normal.x), v = glm::cross(normal, u);
            const auto base = std::uint32_t(p.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                p.push_back(normal + c.x * u + c.y * v);
                n.push_back(normal);
            }
            for (const std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) idx.push_back(base + k);
        }
}

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string numbers(const float* v, int count) {
    std::string out;
    char text[32];
    for (int i = 0; i < count; ++i) {
        std::snprintf(text, sizeof text, "%.9g", double(v[i]));
        out += (i ? ", " : "") + std::string(text);
    }
    return out;
}

struct Written {
    std::string gltf, json;
};

// The scene both ways. The model matrix of the first object and the camera's rotation are the
// same floats in both files; the second object sits under a parent node whose translation adds
// to its own (exact sums of dyadic numbers).
Written writeBothWays(const TempDir& dir) {
    std::vector<glm::vec3> p, n;
    std::vector<std::uint32_t> idx;
    cubeArrays(p, n, idx);
    // The JSON scene's mesh: the cube alone, one node, no material.
    {
        GltfBuilder cube;
        cube.node({{"mesh", cube.mesh({{"POSITION", cube.positions(p)}, {"NORMAL", cube.vec3s(n)}}, cube.indices(idx))}});
        cube.writeGlb(dir.file("cube.glb"));
    }
    const glm::mat4 modelA = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.75f, 0.0f, -0.5f)), glm::radians(30.0f),
                                         glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
    const glm::quat cameraRotation = glm::angleAxis(glm::radians(-12.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    const glm::vec3 eye(0.0f, 1.5f, 7.0f);
    GltfBuilder b;
    const int pa = b.positions(p), na = b.vec3s(n), ia = b.indices(idx);
    const int red = b.material({0.9f, 0.2f, 0.1f}), green = b.material({0.2f, 0.7f, 0.3f});
    for (const int material : {red, green}) {
        json primitive = {{"attributes", {{"POSITION", pa}, {"NORMAL", na}}}, {"indices", ia}, {"material", material}};
        b.doc["meshes"].push_back({{"primitives", json::array({primitive})}});
    }
    std::vector<float> m(glm::value_ptr(modelA), glm::value_ptr(modelA) + 16);
    const int a = b.node({{"mesh", 0}, {"matrix", m}});
    const int child = b.node({{"mesh", 1}, {"translation", {-1.25, 0.25, 0}}, {"scale", {0.5, 0.5, 0.5}}});
    const int parent = b.node({{"translation", {-0.5, 0, 0.5}}, {"children", {child}}});
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "main"}, {"perspective", {{"yfov", 40.0 * M_PI / 180.0}, {"znear", 0.5}, {"zfar", 40}}}}};
    const int camera = b.node({{"camera", 0}, {"translation", {eye.x, eye.y, eye.z}},
                               {"rotation", {cameraRotation.x, cameraRotation.y, cameraRotation.z, cameraRotation.w}}});
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"color", {1, 1, 1}}}}}}}};
    const int light = b.node({{"translation", {3, 4, 5}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.scene({a, parent, camera, light});
    Written out{dir.file("scene.gltf"), dir.file("scene.json")};
    b.writeGltf(out.gltf);

    // The camera as the glTF loader derives it: its node's rotation applied to -Z and +Y.
    const glm::mat4 cameraWorld = glm::translate(glm::mat4(1.0f), eye) * glm::mat4_cast(cameraRotation);
    const glm::vec3 forward = glm::normalize(glm::vec3(cameraWorld * glm::vec4(0, 0, -1, 0)));
    const glm::vec3 up = glm::normalize(glm::vec3(cameraWorld * glm::vec4(0, 1, 0, 0)));
    const glm::vec3 target = eye + forward * 7.0f;
    std::ostringstream j;
    j << "{\"image\": {\"width\": 160, \"height\": 120, \"background\": [0.82, 0.85, 0.88]},\n"
      << " \"camera\": {\"eye\": [" << numbers(&eye.x, 3) << "], \"target\": [" << numbers(&target.x, 3) << "], \"up\": [" << numbers(&up.x, 3)
      << "], \"fovy\": 40, \"near\": 0.5, \"far\": 40},\n"
      << " \"light\": {\"position\": [3, 4, 5, 1]},\n"
      << " \"objects\": [\n"
      << "  {\"mesh\": \"cube.glb\", \"matrix\": [" << numbers(m.data(), 16)
      << "], \"material\": {\"diffuseColor\": [0.9, 0.2, 0.1], \"ambientColor\": [0.1125, 0.025, 0.0125]}},\n"
      << "  {\"mesh\": \"cube.glb\", \"translate\": [-1.75, 0.25, 0.5], \"scale\": 0.5,"
      << " \"material\": {\"diffuseColor\": [0.2, 0.7, 0.3], \"ambientColor\": [0.025, 0.0875, 0.0375]}}]}\n";
    writeText(out.json, j.str());
    return out;
}

}  // namespace

TEST(GltfScene, RendersLikeTheSameSceneWrittenAsJson) {
    TempDir dir;

    const Written w = writeBothWays(dir);
    // The point preset and lighting, so each face's band follows the light's position.
    const std::string shading = " --preset point --lighting point";
    const Outcome fromJson = runCelray("render " + w.json + shading + " -o " + dir.file("json.png"));
    ASSERT_EQ(fromJson.exitCode, 0) << fromJson.output;
    const Outcome fromGltf = runCelray("render " + w.gltf + shading + " --size 160x120 -o " + dir.file("gltf.png"));
    ASSERT_EQ(fromGltf.exitCode, 0) << fromGltf.output;
    const Image8 a = readImage8(dir.file("json.png")), b = readImage8(dir.file("gltf.png"));
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    // Both objects are in the picture: red and green pixels.
    int reddish = 0, greenish = 0;
    for (std::size_t i = 0; i + 2 < a.pixels.size(); i += std::size_t(a.channels)) {
        reddish += a.pixels[i] > 2 * a.pixels[i + 1] && a.pixels[i] > 60;
        greenish += a.pixels[i + 1] > 2 * a.pixels[i] && a.pixels[i + 1] > 60;
    }
    EXPECT_GT(reddish, 100);
    EXPECT_GT(greenish, 30);
    // The glTF camera's look-at comes from its node's rotation in float, the JSON one from the
    // same numbers printed and read back: the two views can differ by a float rounding, which
    // can move an edge pixel's band. Hence identical, or within 1/255 on 99.99 % of pixels.
    const bool identical = bytesOf(dir.file("json.png")) == bytesOf(dir.file("gltf.png"));
    std::cout << "glTF vs JSON: " << (identical ? "byte-identical" : "not byte-identical") << "\n";
    if (identical) return;
    std::size_t off = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) off += std::abs(int(a.pixels[i]) - int(b.pixels[i])) > 1;
    EXPECT_LE(double(off) / double(a.pixels.size()), 1e-4) << off << " of " << a.pixels.size() << " channel values differ by more than 1/255";
}

TEST(GltfScene, InfoListsMeshesMaterialsCamerasAndLights) {
    TempDir dir;
    const Written w = writeBothWays(dir);
    const Outcome r = runCelray("info " + w.gltf);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* expected : {"meshes              2", "materials           2", "cameras             1", "lights              1",
                                 "main: perspective, yfov 40 degrees, znear 0.5, zfar 40, at 0 1.5 7", "light 0: point, colour 1 1 1, at 3 4 5 (used)",
                                 "material 0: diffuse 0.9 0.2 0.1"})
        EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
    const Outcome j = runShell("\"$CELRAY\" info " + w.gltf + " --json 2>/dev/null");
    ASSERT_EQ(j.exitCode, 0) << j.output;
    const json parsed = json::parse(j.output);
    EXPECT_EQ(parsed.at("cameras").size(), 1u);
    EXPECT_EQ(parsed.at("materials").size(), 2u);
    EXPECT_EQ(parsed.at("triangles"), 24);
}

TEST(GltfScene, CameraByNameAndAnUnknownNameListsTheCameras) {
    TempDir dir;
    const Written w = writeBothWays(dir);
    const Outcome ok = runCelray("render " + w.gltf + " --camera main --size 32x24 -o " + dir.file("a.png"));
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    const Outcome bad = runCelray("raster " + w.gltf + " --camera side --size 32x24 -o " + dir.file("b.png"));
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    ASSERT_EQ(bad.lines().size(), 1u) << bad.output;
    EXPECT_EQ(bad.lines()[0], "celray: " + w.gltf + ": has no camera named \"side\" (its cameras: \"main\")");
    const Outcome json = runCelray("render " + w.json + " --camera main -o " + dir.file("c.png"));
    EXPECT_EQ(json.exitCode, 1) << json.output;
    EXPECT_NE(json.output.find("glTF scenes only"), std::string::npos) << json.output;
}
