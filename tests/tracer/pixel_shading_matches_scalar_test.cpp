// A whole sample's colour with fill lights, a spot key and a texture colour: the tracer's lanes
// (every instruction-set variant's geometry, colour and fill kernels, run as the tile kernel runs
// them) against the scalar reference shadePixel (toon_shading.hpp), bit for bit; and a traced
// image against values worked out by hand: a fill light's flat step at a known N.L (full, half,
// none), added to the key's band inside and outside its spot cone.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include "toon/shading/toon_shading.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"
#include <celray/procedural_meshes.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int N = kShadeLanes;

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Objects {
    std::vector<glm::vec3> normals;
    std::vector<glm::uvec3> triangles;
    std::vector<ShadingObject> list;
};

// Two objects with random unit normals (one zero, so a lane lands on the N.V line) and materials.
Objects makeObjects(std::mt19937& rng, const glm::mat4& view) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.0f, 1.0f);
    Objects o;
    for (int i = 0; i < 12; ++i) o.normals.push_back(glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng))));
    o.normals[0] = glm::vec3(0.0f);
    for (unsigned t = 0; t < 10; ++t) o.triangles.emplace_back(t, t + 1, t + 2);
    for (int k = 0; k < 2; ++k) {
        ShadingObject object;
        const glm::mat4 model = glm::rotate(glm::mat4(1.0f), unit(rng), glm::vec3(0, 1, 0));
        object.normalMatrix = glm::mat3(glm::transpose(glm::inverse(view * model)));
        object.normals = o.normals.data();
        object.triangles = o.triangles.data();
        object.vertexCount = k == 1 ? 0 : o.normals.size();
        object.material.ambientColor = glm::vec3(positive(rng), positive(rng), positive(rng)) * 0.2f;
        object.material.diffuseColor = glm::vec3(positive(rng), positive(rng), positive(rng));
        object.material.shininess = 1.0f + positive(rng);
        o.list.push_back(object);
    }
    return o;
}

// A point fill light, a directional one and a spot, in view space as the renderer makes them.
std::vector<LightView> fillLights(const glm::mat4& view) {
    Light point, directional, spot;
    point.position = glm::vec3(-3.0f, 2.0f, 4.0f);
    point.color = glm::vec3(0.3f, 0.6f, 0.9f);
    directional.type = LightType::Directional;
    directional.direction = glm::vec3(0.4f, -1.0f, -0.3f);
    directional.intensity = 0.7f;
    spot.type = LightType::Spot;
    spot.position = glm::vec3(2.0f, 5.0f, 3.0f);
    spot.direction = -spot.position;
    spot.innerAngle = 15.0f;
    spot.outerAngle = 40.0f;
    spot.color = glm::vec3(1.0f, 0.8f, 0.2f);
    return {lightInView(point, view), lightInView(directional, view), lightInView(spot, view)};
}

void expectLanesAreTheScalarPixel(int variant, const char* presetName, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.0f, 1.0f);
    ShadingConstants c;
    c.view = glm::lookAt(glm::vec3(unit(rng), 2.0f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    Light key;
    key.type = LightType::Spot;
    key.position = glm::vec3(3.0f * unit(rng), 4.0f, 5.0f);
    key.intensity = 1.3f;
    key.direction = -key.position;
    key.innerAngle = 10.0f;
    key.outerAngle = 35.0f;
    c.lightView = c.view * key.seedPosition();
    c.key = lightInView(key, c.view);
    c.toon = presetByName(presetName);
    c.toon.lighting = LightingMode::Point;
    c.toon.silhouetteThreshold = silhouetteCutoff(c.toon);
    if (c.toon.model) c.lightColor = glm::vec3(0.9f, 0.7f, 0.5f);
    const Objects objects = makeObjects(rng, c.view);
    const std::vector<LightView> fills = fillLights(c.view);
    const LaneKernels& kernels = *laneKernelVariants()[std::size_t(variant)];
    for (int round = 0; round < 40; ++round) {
        alignas(64) float org[3][N], dir[3][N], t[N], u[N], v[N], weight[N];
        alignas(64) std::uint32_t object[N], primitive[N];
        alignas(64) int hit[N], shadowed[N], on[N];
        glm::vec3 texture[N];
        std::vector<std::vector<bool>> blocked(N, std::vector<bool>(fills.size()));
        for (int i = 0; i < N; ++i) {
            for (int k = 0; k < 3; ++k) org[k][i] = 3.0f * unit(rng), dir[k][i] = unit(rng);
            t[i] = positive(rng), u[i] = 0.5f * positive(rng), v[i] = 0.5f * positive(rng);
            object[i] = std::uint32_t(rng() % 2), primitive[i] = std::uint32_t(rng() % 10);
            hit[i] = rng() % 6 ? -1 : 0;
            shadowed[i] = rng() % 4 ? 0 : -1;
            texture[i] = rng() % 2 ? glm::vec3(positive(rng), positive(rng), positive(rng)) : glm::vec3(1.0f);
            for (std::size_t f = 0; f < fills.size(); ++f) blocked[std::size_t(i)][f] = rng() % 4 == 0;
        }
        const PacketHits hits{org[0], org[1], org[2], dir[0], dir[1], dir[2], t, u, v, object, primitive, hit};
        PacketSurface surface;
        PacketColor colour;
        // The tile kernel's order: surface, texture colour on the diffuse, key colour, fill lights.
        shadeSurface(c, objects.list.data(), hits, surface, variant);
        for (int i = 0; i < N; ++i) {
            surface.diffuseR[i] *= texture[i].r, surface.diffuseG[i] *= texture[i].g, surface.diffuseB[i] *= texture[i].b;
            on[i] = hit[i] && !surface.silhouette[i] ? -1 : 0;
        }
        toonColor(c, surface, shadowed, colour, variant);
        for (std::size_t f = 0; f < fills.size(); ++f) {
            kernels.fillWeights(fills[f], c.toon.bandThreshold, surface, on, weight);
            for (int i = 0; i < N; ++i)
                if (blocked[std::size_t(i)][f]) weight[i] = 0.0f;  // as addFillLights does for a blocked ray
            kernels.addFill(fills[f], surface, weight, colour);
        }
        for (int i = 0; i < N; ++i) {
            if (!hit[i]) continue;
            // The hit record as the vertex shader would interpolate it, in glm.
            const ShadingObject& o = objects.list[object[i]];
            const glm::uvec3 tri = o.triangles[primitive[i]];
            HitRecord record;
            record.normalView = o.normalMatrix * ((1.0f - u[i] - v[i]) * o.normals[tri.x] + u[i] * o.normals[tri.y] + v[i] * o.normals[tri.z]);
            const glm::vec3 world = glm::vec3(org[0][i], org[1][i], org[2][i]) + t[i] * glm::vec3(dir[0][i], dir[1][i], dir[2][i]);
            record.positionView = glm::vec3(c.view * glm::vec4(world, 1.0f));
            record.lightView = c.lightView;
            record.shadowed = shadowed[i] != 0;
            const ToonSample expected = shadePixel(record, o.material, texture[i], c.toon, c.lightColor, c.key, fills, blocked[std::size_t(i)]);
            SCOPED_TRACE(std::string(kernels.name) + " " + presetName + ", round " + std::to_string(round) + ", lane " + std::to_string(i));
            EXPECT_TRUE(sameBits(colour.r[i], expected.color.r)) << colour.r[i] << " vs " << expected.color.r;
            EXPECT_TRUE(sameBits(colour.g[i], expected.color.g)) << colour.g[i] << " vs " << expected.color.g;
            EXPECT_TRUE(sameBits(colour.b[i], expected.color.b)) << colour.b[i] << " vs " << expected.color.b;
            EXPECT_EQ(surface.silhouette[i] != 0, expected.silhouette);
        }
    }
}

}  // namespace

TEST(PixelShading, LanesWithFillLightsSpotKeyAndTextureAreTheScalarPixel) {
    for (int variant = 0; variant < int(laneKernelVariants().size()); ++variant)
        for (const char* preset : {"seed", "point", "cel", "soft"}) expectLanesAreTheScalarPixel(variant, preset, 31 + unsigned(variant));
}

// A plane seen from above, lit by a spot key straight down and by three directional fill lights at
// known angles to its normal: N.L = 1 (the full step), bandThreshold + half the step width (half
// of it: smoothstep's middle) and bandThreshold - 0.1 (none).
TEST(PixelShading, TracedPlaneIsTheKeyBandPlusEachFillStepAtItsKnownNL) {
    Scene scene = sceneWithMesh(makeGroundPlane(4.0f, 0.0f, 8), 101, 101);
    scene.camera.eye = glm::vec3(0.0f, 6.0f, 0.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
    scene.camera.fovy = 60.0f;
    scene.camera.near = 0.5f;
    scene.camera.far = 20.0f;
    scene.toon.lighting = LightingMode::Point;  // towards the key's position, not the seed's fixed direction
    const ToonPreset& toon = scene.toon;
    const float b = toon.bandThreshold;
    const float keyIntensity = 0.5f * (b + toon.highlightThreshold);  // N.L = 1 under the spot: the mid band
    Light& key = scene.keyLight();
    key.type = LightType::Spot;
    key.position = glm::vec3(0.0f, 3.0f, 0.0f);
    key.intensity = keyIntensity;
    key.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    key.innerAngle = 20.0f;
    key.outerAngle = 25.0f;
    const float cosines[3] = {1.0f, b + 0.5f * kFillStepWidth, b - 0.1f};
    const float steps[3] = {1.0f, 0.5f, 0.0f};
    const glm::vec3 colours[3] = {glm::vec3(0.2f, 0.1f, 0.05f), glm::vec3(0.1f, 0.3f, 0.2f), glm::vec3(0.5f, 0.5f, 0.5f)};
    for (int k = 0; k < 3; ++k) {
        Light fill;
        fill.type = LightType::Directional;
        const float c = cosines[k], s = std::sqrt(1.0f - c * c);
        fill.direction = glm::vec3(s, -c, 0.0f);  // travels down at acos(c) from the normal
        fill.color = colours[k];
        scene.lights.push_back(fill);
    }
    const Material& m = scene.objects[0].material;
    glm::vec3 fillSum(0.0f);
    for (int k = 0; k < 3; ++k) fillSum += m.diffuseColor * colours[k] * steps[k];
    const glm::vec3 underSpot = (m.ambientColor + m.diffuseColor * keyIntensity) * toon.midScale + fillSum;
    const glm::vec3 outsideSpot = m.ambientColor * toon.lowScale + fillSum;  // the key's intensity is 0 there
    const Framebuffer image = renderScene(scene);
    const glm::vec3 centre(image.color[image.index(50, 50)]), corner(image.color[image.index(3, 3)]);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(centre[c], underSpot[c], 2e-5f) << c;
        EXPECT_NEAR(corner[c], outsideSpot[c], 2e-5f) << c;
    }
    EXPECT_EQ(image.records[image.index(50, 50)].band, ToonBand::Mid);
    EXPECT_EQ(image.records[image.index(3, 3)].band, ToonBand::Low);
}
