// The one translation unit that compiles tinygltf's implementation.
#define TINYGLTF_IMPLEMENTATION
#include "toon/mesh/gltf_model.hpp"

#include <cstring>
#include <stdexcept>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <celray/error.hpp>
#include "toon/base/input_file.hpp"

namespace celray {

namespace {

// tinygltf joins its messages with newlines (and sometimes ends one with a full stop and a newline);
// celray's errors are one line.
std::string oneLine(const std::string& text) {
    std::string out;
    bool pendingBreak = false;
    for (const char c : text) {
        if (c == '\n' || c == '\r') {
            pendingBreak = !out.empty();
            continue;
        }
        if (pendingBreak) {
            out += (out.back() == '.' ? " " : "; ");
            pendingBreak = false;
        }
        out += (c == '\t' ? ' ' : c);
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
    return out;
}

// Keeps the encoded bytes as they are (as_is): decoding belongs to the texture code.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes, int size, void*) {
    if (size < 0) return false;
    image->as_is = true;
    image->image.assign(bytes, bytes + size);
    return true;
}

// External buffers through celray's own checks: a regular file only, so a URI naming a FIFO or a
// device (/dev/zero) cannot block or exhaust the reader. `allow` is null when no file may be read.
bool readBufferFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* allow) {
    try {
        if (!allow) throw std::runtime_error(path + ": external files are not read here");
        const std::string bytes = readTextFile(path, "glTF buffer");
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const std::exception& e) {
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}

// A file tinygltf cannot parse may just use a compression extension that moves its data out of
// the plain accessors (Draco, meshopt): named first, it is the reason a user can act on.
std::string requiredExtensionNote(const std::string& bytes, bool binary) {
    std::string text = bytes;
    if (binary) {
        std::uint32_t length = 0;
        if (bytes.size() < 20) return "";
        std::memcpy(&length, bytes.data() + 12, 4);
        text = bytes.substr(20, std::min<std::size_t>(length, bytes.size() - 20));
    }
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (!doc.is_object() || !doc.contains("extensionsRequired") || !doc["extensionsRequired"].is_array()) return "";
    std::string names;
    for (const auto& e : doc["extensionsRequired"])
        if (e.is_string() && e.get<std::string>() != "KHR_lights_punctual" && e.get<std::string>() != "KHR_mesh_quantization")
            names += (names.empty() ? "" : ", ") + e.get<std::string>();
    return names.empty() ? "" : "requires the glTF extension " + names + ", which celray does not support; ";
}

}  // namespace

tinygltf::Model parseGltf(const std::string& bytes, const std::string& name, const std::string& baseDir,
                          std::vector<std::string>& warnings) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedImage, nullptr);
    static int allowFiles = 1;
    tinygltf::FsCallbacks fs{&tinygltf::FileExists, &tinygltf::ExpandFilePath, &readBufferFile, &tinygltf::WriteWholeFile,
                             baseDir.empty() ? nullptr : &allowFiles};
    loader.SetFsCallbacks(fs);
    tinygltf::Model model;
    std::string error, warning;
    if (bytes.size() > std::size_t(UINT32_MAX)) throw fileError(name, "larger than 4 GiB, the glTF limit");
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    bool ok = false;
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                  unsigned(bytes.size()), baseDir)
                    : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), unsigned(bytes.size()), baseDir);
    } catch (const std::out_of_range&) {
        // tinygltf takes &data.at(0) of a GLB buffer it sized to its byteLength: 0 throws
        // vector::_M_range_check, a text that means nothing to the user.
        throw fileError(name, "not a readable glTF file: a buffer or image holds no bytes (byteLength 0)");
    } catch (const std::exception& e) {  // nlohmann or the allocator, on hostile input
        throw fileError(name, std::string("not a readable glTF file: ") + e.what());
    }
    if (!warning.empty()) warnings.push_back(name + ": " + oneLine(warning));
    if (!ok || !error.empty())
        throw fileError(name, requiredExtensionNote(bytes, binary) + "not a readable glTF file: " + (error.empty() ? std::string("the parser rejected it") : oneLine(error)));
    return model;
}

tinygltf::Model readGltfFile(const std::string& path, std::vector<std::string>& warnings) {
    const std::string bytes = readTextFile(path, "glTF");
    std::string folder = std::filesystem::path(path).parent_path().string();
    if (folder.empty()) folder = ".";
    return parseGltf(bytes, path, folder, warnings);
}

}  // namespace celray
