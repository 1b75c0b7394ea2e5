#pragma once
// The render passes' test scene (three spheres at known places), its render, and a Cryptomatte
// decoder written from the specification: shared by the passes' tests.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

namespace celray::testing {

inline constexpr int kWidth = 160, kHeight = 64;
inline const float kSphereX[3] = {-3.0f, 0.0f, 3.0f};

// Three unit spheres on the x axis, the camera 10 units in front of the middle one. The first two
// are named, the third is left to its fallback name.
inline Scene threeSpheres(int samples) {
    Scene scene;
    scene.source = "three spheres";
    scene.image.width = kWidth;
    scene.image.height = kHeight;
    scene.image.samples = samples;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 10.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.camera.fovy = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(2.0f, 3.0f, 20.0f, 1.0f));  // seed lighting: towards (2, 3, 10) in view space
    scene.shadows = true;
    const char* names[3] = {"left", "middle", ""};
    const glm::vec3 diffuse[3] = {{0.8f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.2f}, {0.2f, 0.2f, 0.8f}};
    for (int i = 0; i < 3; ++i) {
        SceneObject object;
        object.name = names[i];
        object.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(kSphereX[i], 0.0f, 0.0f), 1.0f, 96, 48));
        object.material.diffuseColor = diffuse[i];
        scene.objects.push_back(object);
    }
    return scene;
}

inline AovRender renderPasses(const Scene& scene, int threads = 0) {
    const TraceScene traced(scene);
    RenderOptions options;
    options.threads = threads;
    return renderWithAovs(scene, traced, options);
}

// The pixel the centre of sphere i projects to (the camera looks straight at the middle one).
inline std::pair<int, int> sphereCentrePixel(int i) {
    const float halfHeight = std::tan(glm::radians(15.0f)) * 10.0f;  // at the spheres' depth
    const float pixelsPerUnit = float(kHeight) / (2.0f * halfHeight);
    return {int(std::floor(kWidth / 2.0f + kSphereX[i] * pixelsPerUnit)), kHeight / 2};
}

inline const std::vector<float>& plane(const ChannelImage& image, const std::string& name) {
    const std::vector<float>* p = image.find(name);
    if (!p) throw std::runtime_error("no channel " + name);
    return *p;
}

inline float floatOfHex(const std::string& hex) {
    const std::uint32_t bits = std::uint32_t(std::stoul(hex, nullptr, 16));
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// A Cryptomatte decoder after the specification: find the type's metadata key by its name, read
// its manifest, and sum the coverage of every rank whose id is the name's.
struct CryptomatteDecoder {
    const ChannelImage& image;
    std::string type;
    nlohmann::json manifest;

    CryptomatteDecoder(const ChannelImage& i, const std::string& typeName) : image(i), type(typeName) {
        for (const auto& [key, value] : image.attributes) {
            const std::string prefix = "cryptomatte/", suffix = "/name";
            if (key.rfind(prefix, 0) != 0 || value != type || key.size() <= prefix.size() + suffix.size()) continue;
            const std::string id = key.substr(prefix.size(), key.size() - prefix.size() - suffix.size());
            EXPECT_LE(id.size(), 7u);
            EXPECT_EQ(image.attribute(prefix + id + "/hash"), "MurmurHash3_32");
            EXPECT_EQ(image.attribute(prefix + id + "/conversion"), "uint32_to_float32");
            manifest = nlohmann::json::parse(image.attribute(prefix + id + "/manifest"));
        }
    }
    std::vector<float> matte(const std::string& name) const {
        const float id = floatOfHex(manifest.at(name).get<std::string>());
        std::vector<float> out(std::size_t(image.width) * std::size_t(image.height), 0.0f);
        for (int layer = 0; image.find(type + (layer < 10 ? "0" : "") + std::to_string(layer) + ".R"); ++layer) {
            const std::string base = type + (layer < 10 ? "0" : "") + std::to_string(layer) + ".";
            const auto &r = plane(image, base + "R"), &g = plane(image, base + "G"), &b = plane(image, base + "B"), &a = plane(image, base + "A");
            for (std::size_t p = 0; p < out.size(); ++p) out[p] += (r[p] == id ? g[p] : 0.0f) + (b[p] == id ? a[p] : 0.0f);
        }
        return out;
    }
};


// The channels the file stores as half: values whose 11 significant bits are enough (unit
// normals, [0, 1] fractions, small integers); the colour, depth and ids stay 32-bit float.
inline bool storedAsHalf(const std::string& name) {
    for (const char* half : {"A", "N.X", "N.Y", "N.Z", "intensity", "band", "line", "shadow"})
        if (name == half) return true;
    return name.rfind("line.", 0) == 0;
}

// |a - b| within half's rounding of b: half of its last place (2^-11 relative for normal halves,
// 2^-25 absolute below the smallest normal half, 2^-14).
inline bool withinHalfPrecision(float a, float b) {
    if (a == b) return true;
    return std::abs(double(a) - double(b)) <= std::max(std::abs(double(b)) * std::ldexp(1.0, -11), std::ldexp(1.0, -25));
}

}  // namespace celray::testing
