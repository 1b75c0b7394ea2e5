// The fast trace path computes what the straightforward one computes, bit for bit: packet shading
// against shadeToon lane by lane, and packets of primary rays against RayCamera::ray, for every
// instruction-set variant this CPU runs.
#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "toon/shading/toon_shading.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"
#include "tracer/embree/kernel/primary_rays.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"

using namespace celray;

namespace {

constexpr int N = kShadeLanes;

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A few objects with their own model matrices, normals and materials.
struct Fixture {
    std::vector<std::vector<glm::vec3>> normals;
    std::vector<std::vector<glm::uvec3>> triangles;
    std::vector<std::uint32_t> slots;  // objects 1 and 2 with slots: triangle t is slot t % 3
    std::vector<ShadingObject> objects;
    ShadingConstants constants;
};

Material randomMaterial(std::mt19937& rng) {
    std::uniform_real_distribution<float> positive(0.0f, 1.0f);
    Material m;
    m.ambientColor = glm::vec3(positive(rng), positive(rng), positive(rng)) * 0.2f;
    m.diffuseColor = glm::vec3(positive(rng), positive(rng), positive(rng));
    m.shininess = 1.0f + 2.0f * positive(rng);
    return m;
}

// The built-in presets by name, and general models that reach every branch the built-in ones
// leave out: a ramp with a shadow colour, a highlight from the band colour that may not darken,
// hard and soft rims on both sides, several soft bands with a colour band.
ToonPreset testPreset(const std::string& name) {
    ToonPreset p = presetByName(name == "ramp" || name == "multiplier" || name == "hard" ? "point" : name == "powered" ? "cel" : name);
    if (name != "ramp" && name != "multiplier" && name != "hard" && name != "powered") return p;
    ToonModel& m = p.model ? *p.model : p.model.emplace();  // the point preset's look (cel's for powered), with a general model of these
    if (name == "ramp") {
        m.ramp = {glm::vec3(0.1f, 0.2f, 0.3f), glm::vec3(0.5f, 0.4f, 0.45f), glm::vec3(0.7f, 0.9f, 0.6f), glm::vec3(1.0f, 0.95f, 1.0f)};
        m.shadowMode = ShadowColorMode::Color;
        m.shadowColor = glm::vec3(0.2f, 0.1f, 0.3f);
        m.rim.enabled = true;
        m.rim.width = 0.1f;
        m.rim.litSideOnly = false;
    } else if (name == "multiplier") {
        ToonModelBand a, b, c;
        a.level = 0.25f;
        b.above = 0.35f, b.level = 0.7f;
        c.above = 0.75f, c.hasColor = true, c.color = glm::vec3(0.9f, 0.3f, 0.6f);
        m.bands = {a, b, c};
        m.softness = 0.3f;  // the blends about 0.35 and 0.75 overlap
        m.highlight.enabled = true;
        m.highlight.threshold = 0.9f;
        m.highlight.softness = 0.08f;
        m.highlight.multiplier = 0.6f;  // darker than the band: kept from darkening
        m.rim.enabled = true;
        m.rim.threshold = 0.4f;
        m.rim.width = 0.2f;
    } else if (name == "hard") {
        ToonModelBand a, b;
        b.above = 0.5f;
        m.bands = {a, b};
        m.shadowMode = ShadowColorMode::Tint;
        m.shadowColor = glm::vec3(0.5f, 0.6f, 0.9f);
        m.highlight.enabled = true;
        m.highlight.multiplier = 0.5f;
        m.highlight.allowDarker = true;
        m.rim.enabled = true;
        m.rim.threshold = 0.5f;  // a hard rim
    } else if (name == "powered") {
        m.rim.threshold = 0.45f;  // a wide soft rim whose weight is raised to a power
        m.rim.width = 0.4f;
        m.rim.power = 2.5f;
    }
    return p;
}

// How the key light scales the band intensity (key_light.hpp): not at all (the seed's light), by
// its intensity, or by its intensity and a spot cone.
enum class Key { Seed, Intensity, Spot };

Fixture makeFixture(std::mt19937& rng, LightingMode lighting, float lightW, bool slots = false, const char* preset = "seed",
                    Key key = Key::Seed) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    Fixture f;
    f.constants.view = glm::lookAt(glm::vec3(unit(rng), 2.0f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    Light light;
    light.setSeedPosition(glm::vec4(3.0f * unit(rng), 4.0f, 5.0f, lightW));
    f.constants.lightView = f.constants.view * light.seedPosition();
    if (key != Key::Seed) light.intensity = 1.4f;
    // A cone about the direction to the origin, narrow enough that the random points fall inside,
    // in its falloff and outside it.
    if (key == Key::Spot) {
        light.type = LightType::Spot;
        light.direction = -glm::vec3(light.position);
        light.innerAngle = 10.0f;
        light.outerAngle = 35.0f;
    }
    f.constants.key = lightInView(light, f.constants.view);
    f.constants.toon = testPreset(preset);
    f.constants.toon.lighting = lighting;
    // As makeShadingContext: the lane kernels read only the N.V line's cutoff.
    f.constants.toon.silhouetteThreshold = silhouetteCutoff(f.constants.toon);
    if (f.constants.toon.model) f.constants.lightColor = glm::vec3(0.9f, 0.7f, 0.5f);
    for (int o = 0; o < 3; ++o) {
        std::vector<glm::vec3> normals(12);
        for (glm::vec3& n : normals) n = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)));
        normals[0] = glm::vec3(0.0f);  // a zero normal: the silhouette branch, no NaN
        normals[1] = -normals[2];      // opposite normals interpolate to zero halfway
        normals[7] = normals[8] = normals[6];  // triangle 6 flat: the presets' bound of the N.V line and the rim
        std::vector<glm::uvec3> triangles;
        for (unsigned t = 0; t < 10; ++t) triangles.emplace_back(t, t + 1, t + 2);
        triangles.emplace_back(1, 2, 0);
        f.normals.push_back(std::move(normals));
        f.triangles.push_back(std::move(triangles));
    }
    for (int o = 0; o < 3; ++o) {
        const glm::mat4 model = glm::scale(glm::rotate(glm::mat4(1.0f), unit(rng), glm::vec3(0, 1, 0)), glm::vec3(1.0f + o));
        ShadingObject object;
        object.normalMatrix = glm::mat3(glm::transpose(glm::inverse(f.constants.view * model)));
        object.normals = f.normals[o].data();
        object.triangles = f.triangles[o].data();
        object.vertexCount = o == 2 ? 0 : f.normals[o].size();  // object 2: the kernel's scalar gather
        object.material = randomMaterial(rng);
        f.objects.push_back(object);
    }
    if (slots) {
        for (unsigned t = 0; t < 11; ++t) f.slots.push_back(t % 3);
        for (int o = 1; o < 3; ++o) {
            f.objects[o].slots = f.slots.data();
            for (int k = 0; k < 3; ++k) f.objects[o].slotMaterials.push_back(randomMaterial(rng));
        }
    }
    return f;
}

// Sixteen lanes of random hits; `shared` puts every lane on object 1.
struct Lanes {
    alignas(64) float org[3][N], dir[3][N], t[N], u[N], v[N];
    alignas(64) std::uint32_t object[N], primitive[N];
    alignas(64) int hit[N], shadowed[N];
    PacketHits view() const {
        return PacketHits{org[0], org[1], org[2], dir[0], dir[1], dir[2], t, u, v, object, primitive, hit};
    }
};

Lanes randomLanes(std::mt19937& rng, bool shared) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.0f, 1.0f);
    Lanes l;
    for (int i = 0; i < N; ++i) {
        for (int k = 0; k < 3; ++k) {
            l.org[k][i] = 3.0f * unit(rng);
            l.dir[k][i] = unit(rng);
        }
        l.t[i] = positive(rng);
        l.u[i] = positive(rng) * 0.5f;
        l.v[i] = positive(rng) * 0.5f;
        if (i == 3) l.u[i] = l.v[i] = 0.0f;   // exactly on a vertex
        if (i == 4) l.u[i] = l.v[i] = 0.5f;   // halfway between opposite normals
        l.object[i] = shared ? 1u : std::uint32_t(rng() % 3);
        l.primitive[i] = std::uint32_t(rng() % 11);
        l.hit[i] = (rng() % 5) ? -1 : 0;
        l.shadowed[i] = (rng() % 3) == 0 ? -1 : 0;
    }
    return l;
}

// The scalar path the packet code replaced: the hit record the seed's vertex shader would
// interpolate, then shadeToon.
ToonSample reference(const Fixture& f, const Lanes& l, int i, bool shadowed, HitRecord& hit) {
    const ShadingObject& object = f.objects[l.object[i]];
    const glm::uvec3 tri = object.triangles[l.primitive[i]];
    const float u = l.u[i], v = l.v[i];
    const glm::vec3 normal = (1.0f - u - v) * object.normals[tri.x] + u * object.normals[tri.y] + v * object.normals[tri.z];
    const glm::vec3 world = glm::vec3(l.org[0][i], l.org[1][i], l.org[2][i]) + l.t[i] * glm::vec3(l.dir[0][i], l.dir[1][i], l.dir[2][i]);
    hit.normalView = object.normalMatrix * normal;
    hit.positionView = glm::vec3(f.constants.view * glm::vec4(world, 1.0f));
    hit.lightView = f.constants.lightView;
    hit.shadowed = shadowed;
    hit.flat = flatShading(object.normals[tri.x], object.normals[tri.y], object.normals[tri.z]);
    return shadeToon(hit, triangleMaterial(object, l.primitive[i]), f.constants.toon, f.constants.lightColor, f.constants.key);
}

void expectPacketMatchesScalar(int variant, LightingMode lighting, float lightW, bool shared, unsigned seed, bool slots = false,
                               const char* preset = "seed", Key key = Key::Seed) {
    std::mt19937 rng(seed);
    const Fixture f = makeFixture(rng, lighting, lightW, slots, preset, key);
    for (int round = 0; round < 50; ++round) {
        Lanes l = randomLanes(rng, shared);
        // Every other round of a shared packet keeps to slot 0: the one-material broadcast of a slotted object.
        if (slots && shared && round % 2 == 0)
            for (int i = 0; i < N; ++i) l.primitive[i] = 3 * std::uint32_t(rng() % 4);
        PacketSurface surface;
        PacketColor color;
        shadeSurface(f.constants, f.objects.data(), l.view(), surface, variant);
        toonColor(f.constants, surface, l.shadowed, color, variant);
        for (int i = 0; i < N; ++i) {
            if (!l.hit[i]) continue;
            HitRecord hit;
            const ToonSample unshadowed = reference(f, l, i, false, hit);
            const ToonSample sample = reference(f, l, i, l.shadowed[i] != 0, hit);
            SCOPED_TRACE("variant " + shadingVariants()[std::size_t(variant)] + ", round " + std::to_string(round) + ", lane " +
                         std::to_string(i));
            EXPECT_TRUE(sameBits(color.r[i], sample.color.r)) << color.r[i] << " vs " << sample.color.r;
            EXPECT_TRUE(sameBits(color.g[i], sample.color.g)) << color.g[i] << " vs " << sample.color.g;
            EXPECT_TRUE(sameBits(color.b[i], sample.color.b)) << color.b[i] << " vs " << sample.color.b;
            EXPECT_TRUE(sameBits(color.intensity[i], sample.intensity));
            EXPECT_TRUE(sameBits(surface.intensity[i], unshadowed.intensity));
            EXPECT_TRUE(sameBits(surface.facing[i], sample.facing));
            EXPECT_EQ(surface.silhouette[i] != 0, sample.silhouette);
            EXPECT_EQ(surface.spared[i] != 0, hit.flat && !f.constants.toon.grazingFlat);
            EXPECT_TRUE(sameBits(surface.viewX[i], hit.positionView.x));
            EXPECT_TRUE(sameBits(surface.viewZ[i], hit.positionView.z));
            const glm::vec3 toLight = lightDirectionView(hit.lightView, hit.positionView, lighting);
            EXPECT_TRUE(sameBits(surface.lightX[i], toLight.x));
            EXPECT_TRUE(sameBits(surface.lightZ[i], toLight.z));
        }
    }
}

}  // namespace

TEST(PacketShading, EveryVariantIsTheScalarShaderBitForBit) {
    const std::vector<std::string> variants = shadingVariants();
    ASSERT_FALSE(variants.empty());
    EXPECT_EQ(variants.back(), "baseline");
    for (int v = 0; v < int(variants.size()); ++v) {
        expectPacketMatchesScalar(v, LightingMode::Seed, 1.0f, false, 1);
        expectPacketMatchesScalar(v, LightingMode::Seed, 1.0f, true, 2);
        expectPacketMatchesScalar(v, LightingMode::Point, 1.0f, false, 3);
        expectPacketMatchesScalar(v, LightingMode::Point, 1.0f, true, 4);
        expectPacketMatchesScalar(v, LightingMode::Point, 0.0f, false, 5);  // a directional light
    }
}

// The general model's presets, and models reaching its other branches: every lane is the scalar model.
TEST(PacketShading, GeneralPresetsAreTheScalarModelBitForBit) {
    for (int v = 0; v < int(shadingVariants().size()); ++v)
        for (const char* preset : {"cel", "soft", "ramp", "multiplier", "hard", "powered"}) {
            expectPacketMatchesScalar(v, LightingMode::Point, 1.0f, false, 6, false, preset);
            expectPacketMatchesScalar(v, LightingMode::Seed, 1.0f, true, 7, false, preset);
        }
}

// A key light of another intensity, and a spot key, scale every lane's intensity as the scalar
// shader does, for the seed's colour kernel and the general model alike.
TEST(PacketShading, AScalingKeyLightIsTheScalarShaderBitForBit) {
    for (int v = 0; v < int(shadingVariants().size()); ++v)
        for (const char* preset : {"seed", "point", "cel"}) {
            expectPacketMatchesScalar(v, LightingMode::Point, 1.0f, false, 21, false, preset, Key::Intensity);
            expectPacketMatchesScalar(v, LightingMode::Point, 1.0f, true, 22, false, preset, Key::Spot);
            expectPacketMatchesScalar(v, LightingMode::Seed, 1.0f, false, 23, false, preset, Key::Spot);
            expectPacketMatchesScalar(v, LightingMode::Point, 0.0f, true, 24, false, preset, Key::Intensity);
        }
}

TEST(PacketShading, EveryLaneShadesWithItsTrianglesSlotMaterial) {
    for (int v = 0; v < int(shadingVariants().size()); ++v) {
        expectPacketMatchesScalar(v, LightingMode::Seed, 1.0f, false, 11, true);
        expectPacketMatchesScalar(v, LightingMode::Seed, 1.0f, true, 12, true);
        expectPacketMatchesScalar(v, LightingMode::Point, 1.0f, true, 13, true);
    }
}

TEST(PacketShading, LanesWithoutAHitAreBlankAndNotLines) {
    std::mt19937 rng(9);
    const Fixture f = makeFixture(rng, LightingMode::Seed, 1.0f);
    Lanes l = randomLanes(rng, false);
    for (int i = 0; i < N; ++i) l.hit[i] = 0;
    PacketSurface surface;
    shadeSurface(f.constants, f.objects.data(), l.view(), surface);
    for (int i = 0; i < N; ++i) {
        EXPECT_EQ(surface.intensity[i], 0.0f);
        EXPECT_EQ(surface.silhouette[i], 0);
    }
}

TEST(PrimaryRays, PacketsAreRayCameraRaysForEveryVariantSampleAndEdge) {
    Camera camera;
    camera.eye = glm::vec3(0.4f, 2.4f, 5.2f);
    camera.target = glm::vec3(0.0f, 0.55f, 0.0f);
    camera.fovy = 40.0f;
    camera.near = 0.1f;
    camera.far = 100.0f;
    const Camera user = Camera::fromMatrices(glm::lookAt(glm::vec3(-3, 1, 2), glm::vec3(0), glm::vec3(0, 1, 0)),
                                             glm::perspective(glm::radians(60.0f), 1.5f, 0.01f, 1000.0f));
    const int width = 37, height = 23;  // neither a multiple of 4: blocks hang over both edges
    for (const Camera& cam : {camera, user}) {
        const RayCamera rays(cam, width, height);
        for (int samples = 1; samples <= 3; ++samples) {
            const PrimaryRayGrid grid(rays, width, height, samples);
            for (int variant = 0; variant < int(shadingVariants().size()); ++variant) {
                for (int sy = 0; sy < samples; ++sy) {
                    for (int sx = 0; sx < samples; ++sx) {
                        const double offsetX = (sx + 0.5) / samples, offsetY = (sy + 0.5) / samples;
                        // The renderer starts its block grid up to three pixels left of the image.
                        for (int by = 0; by < height; by += 4) {
                            for (int bx = -(by / 4) % 4; bx < width; bx += 4) {
                                const PacketRays packet = packetRays(grid, bx, by, sx, sy, variant);
                                for (int lane = 0; lane < kPacketSize; ++lane) {
                                    const int x = bx + (lane & 3), y = by + (lane >> 2);
                                    ASSERT_EQ(packet.valid[lane] != 0, x >= 0 && x < width && y < height) << bx << "," << by;
                                    if (!packet.valid[lane]) continue;
                                    const PrimaryRay expected = rays.ray(x + offsetX, (height - 1 - y) + offsetY);
                                    for (int k = 0; k < 3; ++k) {
                                        ASSERT_TRUE(sameBits(packet.origin[k][lane], expected.origin[k]))
                                            << "pixel " << x << "," << y << " variant " << variant;
                                        ASSERT_TRUE(sameBits(packet.direction[k][lane], expected.direction[k]))
                                            << "pixel " << x << "," << y << " variant " << variant;
                                    }
                                    glm::vec3 origin, direction;
                                    grid.ray(x, y, sx, sy, origin, direction);
                                    ASSERT_TRUE(sameBits(origin.x, expected.origin.x));
                                    ASSERT_TRUE(sameBits(direction.z, expected.direction.z));
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}
