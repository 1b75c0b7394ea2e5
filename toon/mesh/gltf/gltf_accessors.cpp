#include "toon/mesh/gltf/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>

namespace celray {

namespace {

// A sparse-only accessor of up to this many elements is accepted whatever its buffers hold.
constexpr std::uint64_t kSparseOnlyFloor = 4096;

std::string accessorName(int index) { return "accessor " + std::to_string(index); }

int componentBytes(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

// One component at `p` as a float, by the spec's conversion for normalized integers.
float component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(p[0]) / 255.0f : float(p[0]);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<std::int8_t>(p[0]);
            return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? float(v) / 65535.0f : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return normalized ? float(double(v) / 4294967295.0) : float(v);
        }
        default: return 0.0f;
    }
}

std::uint32_t unsignedComponent(const unsigned char* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

// The first byte of `count` elements of `elementBytes` each, `stride` apart, starting `offset`
// bytes into buffer view `viewIndex`, after checking that all of them lie inside the view and its
// buffer. `what` names the reader in messages.
const unsigned char* checkedRange(const tinygltf::Model& model, int viewIndex, std::uint64_t offset, std::uint64_t count,
                                  std::uint64_t elementBytes, std::uint64_t stride, const std::string& what) {
    if (viewIndex < 0 || std::size_t(viewIndex) >= model.bufferViews.size())
        throw GltfFault(what + " names buffer view " + std::to_string(viewIndex) + ", but the file has " +
                        std::to_string(model.bufferViews.size()));
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(viewIndex)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        throw GltfFault("buffer view " + std::to_string(viewIndex) + " names buffer " + std::to_string(view.buffer) +
                        ", but the file has " + std::to_string(model.buffers.size()));
    const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
    // Every comparison is against what remains, never a sum: offsets come from the file and may
    // be chosen to wrap 64 bits (2^64 - 12 passes "offset + 12 <= length").
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        throw GltfFault("buffer view " + std::to_string(viewIndex) + " reaches past the end of buffer " + std::to_string(view.buffer) + " (" +
                        std::to_string(data.size()) + " bytes)");
    if (count == 0) return data.data() + view.byteOffset;
    // count < 2^32 and stride <= 4096 keep the span below 2^45: it cannot wrap.
    if (count > (std::uint64_t(1) << 32) || stride > 4096) throw GltfFault(what + " reaches past the end of buffer " + std::to_string(view.buffer));
    const std::uint64_t span = stride * (count - 1) + elementBytes;
    if (offset > view.byteLength || span > view.byteLength - offset)
        throw GltfFault(what + " needs " + std::to_string(span) + " bytes of buffer view " + std::to_string(viewIndex) + " (from byte " +
                        std::to_string(offset) + "), which has " + std::to_string(view.byteLength));
    return data.data() + view.byteOffset + offset;
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index) {
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        throw GltfFault(accessorName(index) + " does not exist (the file has " + std::to_string(model.accessors.size()) + ")");
    return model.accessors[std::size_t(index)];
}

// The element stride of an accessor in its view: the view's byteStride, or the packed size.
std::uint64_t strideOf(const tinygltf::Model& model, const tinygltf::Accessor& a, std::uint64_t elementBytes, int index) {
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= model.bufferViews.size()) return elementBytes;
    const std::uint64_t stride = model.bufferViews[std::size_t(a.bufferView)].byteStride;
    if (stride == 0) return elementBytes;
    if (stride < elementBytes) throw GltfFault(accessorName(index) + ": byteStride " + std::to_string(stride) + " is smaller than an element");
    return stride;
}

void applySparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int index, int components, std::vector<float>& out) {
    const auto& s = a.sparse;
    if (s.count <= 0 || std::size_t(s.count) > a.count)
        throw GltfFault(accessorName(index) + ": sparse count " + std::to_string(s.count) + " is not in 1.." + std::to_string(a.count));
    const int indexType = s.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw GltfFault(accessorName(index) + ": sparse indices must be unsigned bytes, shorts or ints");
    if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) throw GltfFault(accessorName(index) + ": negative sparse byteOffset");
    const std::uint64_t indexBytes = std::uint64_t(componentBytes(indexType));
    const std::uint64_t valueBytes = std::uint64_t(componentBytes(a.componentType)) * std::uint64_t(components);
    const unsigned char* indices = checkedRange(model, s.indices.bufferView, std::uint64_t(s.indices.byteOffset), std::uint64_t(s.count),
                                                indexBytes, indexBytes, accessorName(index) + " (sparse indices)");
    const unsigned char* values = checkedRange(model, s.values.bufferView, std::uint64_t(s.values.byteOffset), std::uint64_t(s.count),
                                               valueBytes, valueBytes, accessorName(index) + " (sparse values)");
    const int bytes = componentBytes(a.componentType);
    for (std::uint64_t k = 0; k < std::uint64_t(s.count); ++k) {
        const std::uint32_t target = unsignedComponent(indices + k * indexBytes, indexType);
        if (target >= a.count)
            throw GltfFault(accessorName(index) + ": sparse index " + std::to_string(target) + " is past its " + std::to_string(a.count) +
                            " elements");
        for (int c = 0; c < components; ++c)
            out[std::size_t(target) * std::size_t(components) + std::size_t(c)] =
                component(values + k * valueBytes + std::uint64_t(c * bytes), a.componentType, a.normalized);
    }
}

}  // namespace

std::vector<float> readFloatAccessor(const tinygltf::Model& model, int index, int components) {
    const tinygltf::Accessor& a = accessorAt(model, index);
    const int wantType = components == 2   ? TINYGLTF_TYPE_VEC2
                         : components == 3 ? TINYGLTF_TYPE_VEC3
                         : components == 4 ? TINYGLTF_TYPE_VEC4
                                           : TINYGLTF_TYPE_SCALAR;
    if (a.type != wantType)
        throw GltfFault(accessorName(index) + " has type " + std::to_string(a.type) + ", expected " +
                        (components == 1 ? std::string("SCALAR") : "VEC" + std::to_string(components)));
    const int bytes = componentBytes(a.componentType);
    if (bytes == 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw GltfFault(accessorName(index) + " has component type " + std::to_string(a.componentType) + ", not one for vertex data");
    if (a.count > (std::size_t(1) << 28)) throw GltfFault(accessorName(index) + " claims " + std::to_string(a.count) + " elements");
    const std::uint64_t elementBytes = std::uint64_t(bytes) * std::uint64_t(components);
    std::vector<float> out;
    if (a.bufferView >= 0) {
        const std::uint64_t stride = strideOf(model, a, elementBytes, index);
        const unsigned char* base = checkedRange(model, a.bufferView, a.byteOffset, a.count, elementBytes, stride, accessorName(index));
        out.resize(a.count * std::size_t(components));
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < components; ++c)
                out[i * std::size_t(components) + std::size_t(c)] = component(base + i * stride + std::uint64_t(c * bytes), a.componentType, a.normalized);
    } else {
        if (!a.sparse.isSparse) throw GltfFault(accessorName(index) + " has neither a buffer view nor sparse values");
        // Its elements are zeros but for the substitutions, so the count costs the file nothing:
        // it may claim no more elements than its buffers could hold at one byte each, the most a
        // stored accessor could. (A 1 KB file claiming 2^24 would cost gigabytes downstream.)
        std::uint64_t fileBytes = 0;
        for (const tinygltf::Buffer& buffer : model.buffers) fileBytes += buffer.data.size();
        if (a.count > std::max<std::uint64_t>(fileBytes, kSparseOnlyFloor))
            throw GltfFault(accessorName(index) + " has no buffer view and claims " + std::to_string(a.count) +
                            " elements, more than the file's buffers hold (" + std::to_string(fileBytes) + " bytes)");
        out.assign(a.count * std::size_t(components), 0.0f);
    }
    if (a.sparse.isSparse) applySparse(model, a, index, components, out);
    return out;
}

std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& a = accessorAt(model, index);
    if (a.type != TINYGLTF_TYPE_SCALAR) throw GltfFault(accessorName(index) + " (indices) is not SCALAR");
    const int type = a.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw GltfFault(accessorName(index) + " (indices) must hold unsigned bytes, shorts or ints");
    if (a.sparse.isSparse) throw GltfFault(accessorName(index) + ": sparse index accessors are not supported");
    if (a.count > (std::size_t(1) << 30)) throw GltfFault(accessorName(index) + " claims " + std::to_string(a.count) + " indices");
    const std::uint64_t bytes = std::uint64_t(componentBytes(type));
    const std::uint64_t stride = strideOf(model, a, bytes, index);
    if (a.bufferView < 0) throw GltfFault(accessorName(index) + " (indices) has no buffer view");
    const unsigned char* base = checkedRange(model, a.bufferView, a.byteOffset, a.count, bytes, stride, accessorName(index));
    std::vector<std::uint32_t> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) out[i] = unsignedComponent(base + i * stride, type);
    return out;
}

}  // namespace celray
