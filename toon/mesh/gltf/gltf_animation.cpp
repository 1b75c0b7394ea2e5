// glTF animations read, checked and sampled by the glTF 2.0 spec's rules (section 3.11 and its
// appendix on interpolation).
#include "toon/mesh/gltf/gltf_animation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <celray/error.hpp>
#include "toon/mesh/gltf/gltf_accessors.hpp"

namespace celray {

namespace {

std::string animationLabel(const tinygltf::Animation& a, std::size_t index) {
    return "animation " + std::to_string(index) + (a.name.empty() ? "" : " (\"" + echoed(a.name) + "\")");
}

// A quaternion stored x, y, z, w, normalised; a zero or non-finite one is the identity.
glm::dquat unitQuaternion(double x, double y, double z, double w) {
    const glm::dquat q(w, x, y, z);
    const double length = glm::length(q);
    return length > 0.0 && std::isfinite(length) ? q / length : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

glm::mat4 trsMatrix(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), t);
    m = m * glm::mat4_cast(r);
    m = glm::scale(m, s);
    return glm::mat4(m);
}

GltfChannel readChannel(const tinygltf::Model& model, const tinygltf::Animation& animation, const tinygltf::AnimationChannel& c) {
    GltfChannel out;
    out.node = c.target_node;
    if (c.target_node < 0 || std::size_t(c.target_node) >= model.nodes.size())
        throw GltfFault("targets node " + std::to_string(c.target_node) + ", but the file has " + std::to_string(model.nodes.size()));
    if (model.nodes[std::size_t(c.target_node)].matrix.size() == 16)
        throw GltfFault("animates node " + std::to_string(c.target_node) + ", which has a matrix (the spec allows animated nodes translation, rotation and scale only)");
    int components = 3;
    if (c.target_path == "translation") out.path = GltfAnimatedPath::Translation;
    else if (c.target_path == "scale") out.path = GltfAnimatedPath::Scale;
    else if (c.target_path == "rotation") out.path = GltfAnimatedPath::Rotation, components = 4;
    else throw GltfFault("animates the unknown path \"" + echoed(c.target_path) + "\"");
    if (c.sampler < 0 || std::size_t(c.sampler) >= animation.samplers.size())
        throw GltfFault("names sampler " + std::to_string(c.sampler) + ", but the animation has " + std::to_string(animation.samplers.size()));
    const tinygltf::AnimationSampler& s = animation.samplers[std::size_t(c.sampler)];
    if (s.interpolation.empty() || s.interpolation == "LINEAR") out.interpolation = GltfInterpolation::Linear;
    else if (s.interpolation == "STEP") out.interpolation = GltfInterpolation::Step;
    else if (s.interpolation == "CUBICSPLINE") out.interpolation = GltfInterpolation::CubicSpline;
    else throw GltfFault("sampler " + std::to_string(c.sampler) + " has the unknown interpolation \"" + echoed(s.interpolation) + "\"");
    out.times = readFloatAccessor(model, s.input, 1);
    const std::vector<float> flat = readFloatAccessor(model, s.output, components);
    if (out.times.empty()) throw GltfFault("sampler " + std::to_string(c.sampler) + " has no keyframes");
    for (std::size_t k = 0; k < out.times.size(); ++k) {
        if (!std::isfinite(out.times[k])) throw GltfFault("sampler " + std::to_string(c.sampler) + ": key time " + std::to_string(k) + " is not a finite number");
        if (k > 0 && !(out.times[k] > out.times[k - 1]))
            throw GltfFault("sampler " + std::to_string(c.sampler) + ": key times do not increase (key " + std::to_string(k) + " is at " +
                            std::to_string(out.times[k]) + " s, after " + std::to_string(out.times[k - 1]) + " s)");
    }
    const std::size_t perKey = out.interpolation == GltfInterpolation::CubicSpline ? 3 : 1;
    const std::size_t values = flat.size() / std::size_t(components);
    if (values != out.times.size() * perKey)
        throw GltfFault("sampler " + std::to_string(c.sampler) + " has " + std::to_string(out.times.size()) + " key times and " + std::to_string(values) +
                        " values (" + s.interpolation + " needs " + (perKey == 3 ? "three per key: in-tangent, value, out-tangent" : "one per key") + ")");
    out.values.resize(values);
    for (std::size_t v = 0; v < values; ++v) {
        glm::vec4 value(0.0f);
        for (int k = 0; k < components; ++k) value[k] = flat[v * std::size_t(components) + std::size_t(k)];
        if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z) || !std::isfinite(value.w))
            throw GltfFault("sampler " + std::to_string(c.sampler) + ": value " + std::to_string(v) + " is not a finite number");
        out.values[v] = value;
    }
    return out;
}

// The spec's slerp: the shorter arc, linear where the two are (nearly) the same rotation.
glm::dquat slerpShorter(glm::dquat a, glm::dquat b, double s) {
    double d = glm::dot(a, b);
    if (d < 0.0) b = -b, d = -d;
    if (d > 0.9995) return glm::normalize(a * (1.0 - s) + b * s);
    const double angle = std::acos(std::min(d, 1.0));
    const double sine = std::sin(angle);
    return glm::normalize(a * (std::sin(angle * (1.0 - s)) / sine) + b * (std::sin(angle * s) / sine));
}

glm::dquat asQuaternion(const glm::vec4& v) { return glm::dquat(double(v.w), double(v.x), double(v.y), double(v.z)); }
glm::vec4 fromQuaternion(const glm::dquat& q) { return glm::vec4(float(q.x), float(q.y), float(q.z), float(q.w)); }

}  // namespace

std::vector<GltfNodeRest> gltfNodeRests(const tinygltf::Model& model) {
    std::vector<GltfNodeRest> out(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const tinygltf::Node& node = model.nodes[i];
        GltfNodeRest& r = out[i];
        if (node.matrix.size() == 16) {
            glm::dmat4 m;
            std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(m));  // column-major, as glTF stores it
            r.hasMatrix = true;
            r.matrix = glm::mat4(m);
            continue;
        }
        if (node.translation.size() == 3) r.translation = glm::dvec3(node.translation[0], node.translation[1], node.translation[2]);
        if (node.rotation.size() == 4) r.rotation = unitQuaternion(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]);
        if (node.scale.size() == 3) r.scale = glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
    }
    return out;
}

glm::mat4 gltfLocalMatrix(const GltfNodeRest& rest) {
    return rest.hasMatrix ? rest.matrix : trsMatrix(rest.translation, rest.rotation, rest.scale);
}

std::vector<GltfAnimation> readGltfAnimations(const tinygltf::Model& model, const std::string& name, std::vector<std::string>& warnings) {
    std::vector<GltfAnimation> out;
    std::size_t weights = 0;
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& animation = model.animations[a];
        GltfAnimation read;
        read.name = animation.name.empty() ? "animation " + std::to_string(a) : animation.name;
        for (std::size_t c = 0; c < animation.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = animation.channels[c];
            if (channel.target_path == "weights") {
                ++weights;
                continue;
            }
            // A channel without a node targets what an extension names (KHR_animation_pointer): not ours.
            if (channel.target_node < 0) continue;
            try {
                read.channels.push_back(readChannel(model, animation, channel));
            } catch (const GltfFault& e) {
                throw fileError(name, animationLabel(animation, a) + " channel " + std::to_string(c) + ": " + e.what());
            }
            read.duration = std::max(read.duration, double(read.channels.back().times.back()));
        }
        out.push_back(std::move(read));
    }
    if (weights > 0)
        warnings.push_back(echoed(name) + ": ignored: " + std::to_string(weights) + " animation channels of morph-target weights (the base shape is drawn)");
    return out;
}

glm::vec4 sampleGltfChannel(const GltfChannel& channel, double seconds) {
    const std::vector<float>& times = channel.times;
    const bool cubic = channel.interpolation == GltfInterpolation::CubicSpline;
    const auto value = [&](std::size_t key) { return channel.values[cubic ? 3 * key + 1 : key]; };
    const bool rotation = channel.path == GltfAnimatedPath::Rotation;
    const auto finish = [&](const glm::vec4& v) { return rotation ? fromQuaternion(glm::normalize(asQuaternion(v))) : v; };
    if (!(seconds > double(times.front()))) return finish(value(0));  // before the first key (and NaN)
    if (seconds >= double(times.back())) return finish(value(times.size() - 1));
    // The key interval [times[k], times[k + 1]) holding the time.
    const std::size_t k = std::size_t(std::upper_bound(times.begin(), times.end(), float(seconds)) - times.begin()) - 1;
    const std::size_t next = std::min(k + 1, times.size() - 1);
    if (channel.interpolation == GltfInterpolation::Step || next == k) return finish(value(k));
    const double t0 = times[k], t1 = times[next];
    const double interval = t1 - t0;
    const double s = std::clamp((seconds - t0) / interval, 0.0, 1.0);
    if (channel.interpolation == GltfInterpolation::Linear) {
        if (rotation) return fromQuaternion(slerpShorter(asQuaternion(value(k)), asQuaternion(value(next)), s));
        return glm::vec4(glm::dvec4(value(k)) * (1.0 - s) + glm::dvec4(value(next)) * s);
    }
    // Cubic Hermite: the tangents are per second, so scaled by the interval (the spec's appendix).
    const glm::dvec4 v0(value(k)), v1(value(next));
    const glm::dvec4 out0(channel.values[3 * k + 2]), in1(channel.values[3 * next]);
    const double s2 = s * s, s3 = s2 * s;
    const glm::dvec4 p = (2.0 * s3 - 3.0 * s2 + 1.0) * v0 + interval * (s3 - 2.0 * s2 + s) * out0 + (-2.0 * s3 + 3.0 * s2) * v1 +
                         interval * (s3 - s2) * in1;
    return finish(glm::vec4(p));
}

std::vector<glm::mat4> gltfPose(const std::vector<GltfNodeRest>& rests, const GltfAnimation* animation, double seconds) {
    std::vector<GltfNodeRest> posed = rests;
    std::vector<char> moved(rests.size(), 0);
    if (animation)
        for (const GltfChannel& channel : animation->channels) {
            if (channel.node < 0 || std::size_t(channel.node) >= posed.size()) continue;
            const glm::vec4 v = sampleGltfChannel(channel, seconds);
            GltfNodeRest& r = posed[std::size_t(channel.node)];
            if (channel.path == GltfAnimatedPath::Translation) r.translation = glm::dvec3(v);
            else if (channel.path == GltfAnimatedPath::Scale) r.scale = glm::dvec3(v);
            else r.rotation = unitQuaternion(v.x, v.y, v.z, v.w);
            moved[std::size_t(channel.node)] = 1;
        }
    std::vector<glm::mat4> out(rests.size());
    for (std::size_t i = 0; i < rests.size(); ++i) out[i] = gltfLocalMatrix(moved[i] ? posed[i] : rests[i]);
    return out;
}

}  // namespace celray
