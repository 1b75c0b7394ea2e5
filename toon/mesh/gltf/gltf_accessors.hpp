#pragma once
// glTF accessors read into plain arrays, every offset checked against its buffer view and buffer
// (tinygltf parses the JSON but checks few of the byte ranges an accessor implies).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "toon/mesh/gltf/gltf_model.hpp"

namespace celray {

// What is wrong with the file, without its name (the caller adds it and where it was reading).
struct GltfFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Accessor `index` as `components` floats per element (1 for SCALAR, 2 for VEC2, 3 for VEC3, 4 for VEC4), integer components
// converted as the spec's `normalized` rule says. A sparse accessor's substitutions are applied; an
// accessor without a buffer view reads as zeros, as the spec says. Throws GltfFault.
std::vector<float> readFloatAccessor(const tinygltf::Model& model, int index, int components);

// A SCALAR accessor of unsigned bytes, shorts or ints (indices). Throws GltfFault.
std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int index);

}  // namespace celray
