// The fill lights' lane kernels: each variant's step * cone and term are the scalar reference's
// (fillLightWeight, fillLightTerm) bit for bit, and equal values worked out by hand where the
// geometry makes them known.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "toon/shading/fill_light.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"

using namespace celray;

namespace {

constexpr int N = kShadeLanes;

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

LightView lightOf(LightType type) {
    Light light;
    light.type = type;
    light.position = glm::vec3(1.0f, 2.0f, 1.5f);
    light.direction = glm::vec3(-0.4f, -1.0f, -0.3f);
    light.color = glm::vec3(0.9f, 0.6f, 0.3f);
    light.intensity = 0.7f;
    light.innerAngle = 15.0f;
    light.outerAngle = 40.0f;
    return lightInView(light, glm::mat4(1.0f));
}

void randomSurface(std::mt19937& rng, PacketSurface& s, int* on) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.0f, 1.0f);
    for (int i = 0; i < N; ++i) {
        const glm::vec3 n = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)));
        s.normalX[i] = n.x, s.normalY[i] = n.y, s.normalZ[i] = n.z;
        s.viewX[i] = unit(rng), s.viewY[i] = unit(rng), s.viewZ[i] = unit(rng) - 2.0f;
        s.diffuseR[i] = positive(rng), s.diffuseG[i] = positive(rng), s.diffuseB[i] = positive(rng);
        on[i] = rng() % 4 ? -1 : 0;
    }
    // Lane 0 at a point light's own position: no direction, no light.
    s.viewX[0] = 1.0f, s.viewY[0] = 2.0f, s.viewZ[0] = 1.5f;
    on[0] = -1;
}

}  // namespace

TEST(FillLightLanes, EveryVariantIsTheScalarRuleBitForBit) {
    for (const LaneKernels* kernels : laneKernelVariants()) {
        SCOPED_TRACE(kernels->name);
        std::mt19937 rng(5);
        for (const LightType type : {LightType::Point, LightType::Directional, LightType::Spot}) {
            const LightView light = lightOf(type);
            for (int round = 0; round < 40; ++round) {
                PacketSurface s;
                alignas(64) int on[N];
                randomSurface(rng, s, on);
                alignas(64) float weight[N];
                kernels->fillWeights(light, 0.2f, s, on, weight);
                PacketColor color;
                for (int i = 0; i < N; ++i) color.r[i] = color.g[i] = color.b[i] = 0.25f * float(i);
                kernels->addFill(light, s, weight, color);
                for (int i = 0; i < N; ++i) {
                    const glm::vec3 n(s.normalX[i], s.normalY[i], s.normalZ[i]), p(s.viewX[i], s.viewY[i], s.viewZ[i]);
                    const float expected = on[i] ? fillLightWeight(light, n, p, 0.2f) : 0.0f;
                    ASSERT_TRUE(sameBits(weight[i], expected)) << "lane " << i << ": " << weight[i] << " vs " << expected;
                    glm::vec3 sum(0.25f * float(i));
                    if (expected > 0.0f) sum += fillLightTerm(light, glm::vec3(s.diffuseR[i], s.diffuseG[i], s.diffuseB[i]), expected);
                    EXPECT_TRUE(sameBits(color.r[i], sum.r) && sameBits(color.g[i], sum.g) && sameBits(color.b[i], sum.b)) << "lane " << i;
                }
                if (type != LightType::Directional) EXPECT_EQ(weight[0], 0.0f);
            }
        }
    }
}

// A directional light straight along the normal: N.L = 1, far past the step, full weight, and the
// term is diffuse * colour * intensity; against the normal, nothing.
TEST(FillLightLanes, KnownWeightsAlongAndAgainstTheNormal) {
    Light along;
    along.type = LightType::Directional;
    along.direction = glm::vec3(0.0f, 0.0f, -1.0f);  // travelling down -z: lights normals facing +z
    along.color = glm::vec3(0.5f, 1.0f, 0.25f);
    along.intensity = 2.0f;
    const LightView light = lightInView(along, glm::mat4(1.0f));
    for (const LaneKernels* kernels : laneKernelVariants()) {
        PacketSurface s{};
        alignas(64) int on[N];
        for (int i = 0; i < N; ++i) {
            s.normalZ[i] = i % 2 ? -1.0f : 1.0f;
            s.diffuseR[i] = s.diffuseG[i] = s.diffuseB[i] = 0.5f;
            on[i] = -1;
        }
        alignas(64) float weight[N];
        kernels->fillWeights(light, 0.2f, s, on, weight);
        PacketColor color{};
        kernels->addFill(light, s, weight, color);
        for (int i = 0; i < N; ++i) {
            EXPECT_EQ(weight[i], i % 2 ? 0.0f : 1.0f) << kernels->name << " lane " << i;
            EXPECT_EQ(color.r[i], i % 2 ? 0.0f : 0.5f);
            EXPECT_EQ(color.g[i], i % 2 ? 0.0f : 1.0f);
            EXPECT_EQ(color.b[i], i % 2 ? 0.0f : 0.25f);
        }
    }
}
