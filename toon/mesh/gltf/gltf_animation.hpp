#pragma once
// glTF node animation: the translation, rotation and scale channels of a file's animations, read
// and checked once, and sampled at any time with the spec's STEP, LINEAR (slerp for rotations) and
// CUBICSPLINE rules. A pose is every node's local transform at one time; the hierarchy composes
// them (gltf_content.hpp). Morph-target weights are not animated (one warning).
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "toon/mesh/gltf/gltf_model.hpp"

namespace celray {

enum class GltfInterpolation { Step, Linear, CubicSpline };
enum class GltfAnimatedPath { Translation, Rotation, Scale };

struct GltfChannel {
    int node = 0;
    GltfAnimatedPath path = GltfAnimatedPath::Translation;
    GltfInterpolation interpolation = GltfInterpolation::Linear;
    std::vector<float> times;  // strictly increasing, finite
    // One per key (xyz for translation and scale, xyzw for a rotation); CUBICSPLINE has three per
    // key, in-tangent, value, out-tangent, as the file stores them.
    std::vector<glm::vec4> values;
};

struct GltfAnimation {
    std::string name;       // the file's, or "animation N"
    double duration = 0.0;  // the last key time of any channel, seconds
    std::vector<GltfChannel> channels;
};

// A node's rest transform as the file gives it: a matrix, or translation, rotation, scale.
struct GltfNodeRest {
    bool hasMatrix = false;
    glm::mat4 matrix{1.0f};
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // normalised; a zero or non-finite one is the identity
    glm::dvec3 scale{1.0};
};

std::vector<GltfNodeRest> gltfNodeRests(const tinygltf::Model& model);

// T * R * S (or the matrix), as the node's local transform.
glm::mat4 gltfLocalMatrix(const GltfNodeRest& rest);

// Every animation of the file. Channels that animate morph-target weights are dropped with one
// warning line "<name>: ...". Throws Error("<name>: animation ...: <what>") for a channel or sampler
// out of range, a node with a matrix that is animated, accessor types or counts that do not fit,
// times that do not increase, NaN or infinite keys.
std::vector<GltfAnimation> readGltfAnimations(const tinygltf::Model& model, const std::string& name, std::vector<std::string>& warnings);

// The channel's value at `seconds`: the first key's before it, the last key's after it (a rotation
// normalised).
glm::vec4 sampleGltfChannel(const GltfChannel& channel, double seconds);

// Every node's local transform at `seconds` of `animation` (nullptr: the rest pose). A node no
// channel animates keeps gltfLocalMatrix of its rest, bit for bit.
std::vector<glm::mat4> gltfPose(const std::vector<GltfNodeRest>& rests, const GltfAnimation* animation, double seconds);

}  // namespace celray
