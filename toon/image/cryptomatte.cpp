#include "toon/image/cryptomatte.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <utility>

namespace celray {

namespace {

std::uint32_t rotateLeft(std::uint32_t x, int r) { return (x << r) | (x >> (32 - r)); }

std::uint32_t mixBlock(std::uint32_t k) {
    k *= 0xcc9e2d51u;
    k = rotateLeft(k, 15);
    return k * 0x1b873593u;
}

std::string hex8(std::uint32_t bits) {
    char text[9];
    std::snprintf(text, sizeof text, "%08x", bits);
    return text;
}

void appendJsonString(std::string& out, const std::string& text) {
    out += '"';
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char escaped[7];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", unsigned(c));
            out += escaped;
        } else {
            out += ch;  // UTF-8 passes through as it is
        }
    }
    out += '"';
}

}  // namespace

std::uint32_t murmurHash3_x86_32(std::string_view bytes, std::uint32_t seed) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t length = bytes.size(), blocks = length / 4;
    std::uint32_t h = seed;
    for (std::size_t i = 0; i < blocks; ++i) {
        // Little-endian blocks whatever the machine, so the ids are the same everywhere.
        const unsigned char* b = data + 4 * i;
        const std::uint32_t k = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
        h ^= mixBlock(k);
        h = rotateLeft(h, 13);
        h = h * 5u + 0xe6546b64u;
    }
    const unsigned char* tail = data + 4 * blocks;
    std::uint32_t k = 0;
    switch (length & 3) {
        case 3: k ^= std::uint32_t(tail[2]) << 16; [[fallthrough]];
        case 2: k ^= std::uint32_t(tail[1]) << 8; [[fallthrough]];
        case 1: k ^= std::uint32_t(tail[0]); h ^= mixBlock(k); break;
        default: break;
    }
    h ^= std::uint32_t(length);
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

float cryptomatteId(std::uint32_t hash) {
    const std::uint32_t exponent = std::clamp<std::uint32_t>((hash >> 23) & 0xffu, 1u, 254u);
    const std::uint32_t bits = (hash & 0x807fffffu) | (exponent << 23);
    return glm::uintBitsToFloat(bits);
}

std::string cryptomatteHex(float id) {
    return hex8(glm::floatBitsToUint(id));
}

std::string cryptomatteKey(const std::string& typeName) { return hex8(murmurHash3_x86_32(typeName)).substr(0, 7); }

std::string cryptomatteManifest(const std::vector<std::string>& names) {
    std::map<std::string, std::string> sorted;
    for (const std::string& name : names) sorted.emplace(name, cryptomatteHex(cryptomatteId(name)));
    std::string out = "{";
    for (const auto& [name, hex] : sorted) {
        if (out.size() > 1) out += ',';
        appendJsonString(out, name);
        out += ':';
        appendJsonString(out, hex);
    }
    return out + "}";
}

}  // namespace celray
