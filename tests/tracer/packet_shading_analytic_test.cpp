// The packet shading against values worked out by hand, not against the scalar reference (which
// shares its source with the lanes and so cannot catch a mistake both make): each lane gets a
// constructed normal whose N.L is known, seen head on, and its colour must be the band's formula
// at that N.L, for every instruction-set variant.
#include <cmath>

#include <gtest/gtest.h>

#include "tracer/embree/kernel/packet_shading.hpp"

using namespace celray;

namespace {

constexpr int N = kShadeLanes;

// One object of sixteen flat triangles: triangle i has the normal n_i at all three corners, with
// N.L = cosines[i] for the light along +z (view space is world space: the view is the identity).
struct Scene {
    std::vector<glm::vec3> normals;
    std::vector<glm::uvec3> triangles;
    ShadingObject object;
    ShadingConstants constants;
    alignas(64) float org[3][N], dir[3][N], t[N], u[N], v[N];
    alignas(64) std::uint32_t objectIndex[N], primitive[N];
    alignas(64) int hit[N], shadowed[N];

    Scene(const std::vector<double>& cosines, const ToonPreset& preset) {
        constants.toon = preset;
        constants.toon.silhouetteThreshold = silhouetteCutoff(preset);
        constants.lightView = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);  // a direction: +z in both lighting modes
        constants.lightColor = glm::vec3(0.5f, 1.0f, 0.25f);
        for (int i = 0; i < N; ++i) {
            const double c = cosines[std::size_t(i) % cosines.size()];
            const glm::vec3 n(float(std::sqrt(1.0 - c * c)), 0.0f, float(c));
            for (int k = 0; k < 3; ++k) normals.push_back(n);
            triangles.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
            // Seen along its own normal from 4 units away: N.V = 1, never the silhouette line.
            for (int k = 0; k < 3; ++k) {
                org[k][i] = 0.0f;
                dir[k][i] = -n[k];
            }
            t[i] = 4.0f;
            u[i] = v[i] = 0.25f;
            objectIndex[i] = 0;
            primitive[i] = std::uint32_t(i);
            hit[i] = -1;
            shadowed[i] = 0;
        }
        object.normals = normals.data();
        object.triangles = triangles.data();
        object.vertexCount = normals.size();
        object.material.ambientColor = glm::vec3(0.1f, 0.05f, 0.2f);
        object.material.diffuseColor = glm::vec3(0.8f, 0.4f, 0.6f);
        object.material.shininess = 2.0f;
    }
    PacketHits hits() const { return PacketHits{org[0], org[1], org[2], dir[0], dir[1], dir[2], t, u, v, objectIndex, primitive, hit}; }
    void shade(int variant, PacketSurface& surface, PacketColor& color) const {
        shadeSurface(constants, &object, hits(), surface, variant);
        toonColor(constants, surface, shadowed, color, variant);
    }
};

// Rounding of the normal's construction and normalisation: far below any band's width.
constexpr float kTolerance = 2e-6f;

void expectColor(const PacketColor& color, int lane, const glm::vec3& expected) {
    EXPECT_NEAR(color.r[lane], expected.r, kTolerance) << "lane " << lane;
    EXPECT_NEAR(color.g[lane], expected.g, kTolerance) << "lane " << lane;
    EXPECT_NEAR(color.b[lane], expected.b, kTolerance) << "lane " << lane;
}

const std::vector<double> kCosines = {0.05, 0.15, 0.3, 0.6, 0.9, 0.99, -0.5, 0.5};

}  // namespace

// The seed's bands: (ambient + diffuse * I) times 0.3 below 0.2 and from the highlight on (times
// shininess there), times 0.7 between.
TEST(PacketShadingAnalytic, SeedBandsAtKnownIntensities) {
    for (const LightingMode mode : {LightingMode::Seed, LightingMode::Point}) {
        ToonPreset preset = presetByName("seed");
        preset.lighting = mode;
        for (int variant = 0; variant < int(shadingVariants().size()); ++variant) {
            Scene scene(kCosines, preset);
            scene.shadowed[7] = -1;  // lane 7 (N.L 0.5) in shadow: intensity 0
            PacketSurface surface;
            PacketColor color;
            scene.shade(variant, surface, color);
            const Material& m = scene.object.material;
            for (int lane = 0; lane < N; ++lane) {
                SCOPED_TRACE("variant " + shadingVariants()[std::size_t(variant)]);
                const double c = kCosines[std::size_t(lane) % kCosines.size()];
                const float I = lane == 7 ? 0.0f : float(std::fmax(0.0, c));
                EXPECT_NEAR(color.intensity[lane], I, kTolerance) << "lane " << lane;
                EXPECT_NEAR(surface.facing[lane], 1.0f, kTolerance);
                EXPECT_EQ(surface.silhouette[lane], 0);
                const float scale = I > 0.97f ? 0.3f * m.shininess : I > 0.2f ? 0.7f : 0.3f;
                expectColor(color, lane, (m.ambientColor + m.diffuseColor * I) * scale);
            }
        }
    }
}

// A key light of intensity 0.5 halves every intensity: N.L 0.3 falls to the low band, 0.99 is no
// longer the highlight.
TEST(PacketShadingAnalytic, KeyLightIntensityScalesTheBand) {
    for (int variant = 0; variant < int(shadingVariants().size()); ++variant) {
        Scene scene(kCosines, presetByName("point"));
        Light key;
        key.setSeedPosition(glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
        key.intensity = 0.5f;
        scene.constants.key = lightInView(key, glm::mat4(1.0f));
        PacketSurface surface;
        PacketColor color;
        scene.shade(variant, surface, color);
        const Material& m = scene.object.material;
        for (int lane = 0; lane < N; ++lane) {
            const float I = 0.5f * float(std::fmax(0.0, kCosines[std::size_t(lane) % kCosines.size()]));
            EXPECT_NEAR(color.intensity[lane], I, kTolerance) << "lane " << lane;
            expectColor(color, lane, (m.ambientColor + m.diffuseColor * I) * (I > 0.2f ? 0.7f : 0.3f));
        }
    }
}

// The general model's flat bands: the lowest is ambient + diffuse * level unlit by the light's
// colour, the others carry it; a band of its own colour ignores the material; a shadowed point is
// the lowest band; with softness an intensity exactly on an edge is the two bands' mean.
TEST(PacketShadingAnalytic, GeneralModelBandsAtKnownIntensities) {
    ToonPreset preset = presetByName("point");
    preset.model.emplace();
    ToonModelBand low, mid, top;
    low.above = 0.0f, low.level = 0.2f;
    mid.above = 0.4f, mid.level = 0.6f;
    top.above = 0.8f, top.hasColor = true, top.color = glm::vec3(1.0f, 0.0f, 0.5f);
    preset.model->bands = {low, mid, top};
    for (const float softness : {0.0f, 0.2f}) {
        preset.model->softness = softness;
        // Without softness a point exactly on the edge at 0.4 is either band, by a rounding: 0.45 there.
        const std::vector<double> cosines = {0.1, 0.3, 0.5, 0.7, 0.95, -0.2, 0.6, softness > 0.0f ? 0.4 : 0.45};
        for (int variant = 0; variant < int(shadingVariants().size()); ++variant) {
            Scene scene(cosines, preset);
            scene.shadowed[6] = -1;  // N.L 0.6 in shadow: the lowest band
            PacketSurface surface;
            PacketColor color;
            scene.shade(variant, surface, color);
            const Material& m = scene.object.material;
            const glm::vec3 light = scene.constants.lightColor;
            const glm::vec3 colors[3] = {m.ambientColor + m.diffuseColor * 0.2f, (m.ambientColor + m.diffuseColor * 0.6f) * light,
                                         top.color * light};
            for (int lane = 0; lane < N; ++lane) {
                SCOPED_TRACE("variant " + shadingVariants()[std::size_t(variant)] + ", softness " + std::to_string(softness));
                const double c = lane == 6 ? 0.0 : std::fmax(0.0, cosines[std::size_t(lane) % cosines.size()]);
                const int band = c > 0.8 ? 2 : c > 0.4 ? 1 : 0;
                glm::vec3 expected = colors[band];
                // Softness 0.2: 0.3 and 0.5 lie inside the blend about 0.4 (weights 0 at 0.3 and 1 at 0.5
                // being its ends), 0.7 and 0.95 inside the one about 0.8 (0.7 at its lower end); 0.4 is the
                // middle of the first.
                if (softness > 0.0f && (lane % 8) == 7) expected = (colors[0] + colors[1]) * 0.5f;
                if (softness > 0.0f && (lane % 8) == 1) expected = colors[0];
                if (softness > 0.0f && (lane % 8) == 2) expected = colors[1];
                if (softness > 0.0f && (lane % 8) == 3) expected = colors[1];
                EXPECT_NEAR(color.intensity[lane], float(c), kTolerance) << "lane " << lane;
                expectColor(color, lane, expected);
            }
        }
    }
}
