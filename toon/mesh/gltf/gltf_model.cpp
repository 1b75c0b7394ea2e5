// The one translation unit that compiles tinygltf's implementation.
#define TINYGLTF_IMPLEMENTATION
#include "toon/mesh/gltf/gltf_model.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <celray/error.hpp>
#include "toon/base/input_file.hpp"
#include "toon/mesh/gltf/gltf_files.hpp"

namespace celray {

namespace {

// tinygltf joins its messages with newlines (and sometimes ends one with a full stop and a newline);
// celray's errors are one line. Each of its messages may quote the file (a 100 KB data URI, a
// name), so each is cut as any quoted input is, and only the first few are kept.
std::string oneLine(const std::string& text) {
    constexpr std::size_t kMessages = 4;
    std::vector<std::string> messages;
    std::size_t total = 0;
    for (std::size_t at = 0; at < text.size();) {
        std::size_t end = text.find_first_of("\r\n", at);
        if (end == std::string::npos) end = text.size();
        std::string message = text.substr(at, end - at);
        at = end + 1;
        std::replace(message.begin(), message.end(), '\t', ' ');
        while (!message.empty() && (message.back() == ' ' || message.back() == '\t')) message.pop_back();
        if (message.empty()) continue;
        if (++total <= kMessages) messages.push_back(echoed(message));
    }
    std::string out;
    for (const std::string& m : messages) out += (out.empty() ? "" : out.back() == '.' ? " " : "; ") + m;
    if (total > kMessages) out += "; and " + std::to_string(total - kMessages) + " more";
    return out;
}

// Keeps the encoded bytes as they are (as_is): decoding belongs to the texture code. tinygltf
// hands over an image's buffer view without checking it against its buffer: that is done here,
// on the model being parsed (its buffers and views are read before its images).
bool keepEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int, const unsigned char* bytes, int size,
                      void* parsed) {
    const auto& model = *static_cast<const tinygltf::Model*>(parsed);
    const auto fail = [&](const std::string& why) {
        if (err) *err += "image " + std::to_string(index) + ": " + why + "\n";
        return false;
    };
    if (image->bufferView >= 0) {
        // tinygltf has checked that the view and its buffer exist.
        const tinygltf::BufferView& view = model.bufferViews[std::size_t(image->bufferView)];
        const std::size_t length = model.buffers[std::size_t(view.buffer)].data.size();
        if (view.byteOffset > length || view.byteLength > length - view.byteOffset)
            return fail("buffer view " + std::to_string(image->bufferView) + " reaches past the end of buffer " + std::to_string(view.buffer) +
                        " (" + std::to_string(length) + " bytes)");
        if (view.byteLength > std::size_t(INT32_MAX)) return fail("larger than 2 GiB");
        size = int(view.byteLength);
    }
    if (size < 0) return fail("larger than 2 GiB");
    image->as_is = true;
    image->image.assign(bytes, bytes + size);
    return true;
}
// A file tinygltf cannot parse may just use a compression extension that moves its data out of
// the plain accessors (Draco, meshopt): named first, it is the reason a user can act on.
std::string requiredExtensionNote(const std::string& bytes) {
    const std::string_view text = gltfJsonText(bytes);
    const nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (!doc.is_object() || !doc.contains("extensionsRequired") || !doc["extensionsRequired"].is_array()) return "";
    std::string names;
    for (const auto& e : doc["extensionsRequired"])
        if (e.is_string() && e.get<std::string>() != "KHR_lights_punctual" && e.get<std::string>() != "KHR_mesh_quantization")
            names += (names.empty() ? "" : ", ") + echoed(e.get<std::string>());
    return names.empty() ? "" : "requires the glTF extension " + names + ", which celray does not support; ";
}

}  // namespace

tinygltf::Model parseGltf(const std::string& bytes, const std::string& name, const std::string& baseDir,
                          std::vector<std::string>& warnings) {
    if (bytes.size() > std::size_t(UINT32_MAX)) throw fileError(name, "larger than 4 GiB, the glTF limit");
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedImage, &model);
    GltfFileAccess files(baseDir, gltfJsonText(bytes));
    loader.SetFsCallbacks(files.callbacks());
    std::string error, warning;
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
        throw fileError(name, "not a readable glTF file: " + echoed(e.what()));
    }
    if (!files.refusal().empty()) throw fileError(name, files.refusal());
    if (!warning.empty()) warnings.push_back(echoed(name) + ": " + oneLine(warning));
    if (!ok || !error.empty())
        throw fileError(name, requiredExtensionNote(bytes) + "not a readable glTF file: " + (error.empty() ? std::string("the parser rejected it") : oneLine(error)));
    return model;
}

tinygltf::Model readGltfFile(const std::string& path, std::vector<std::string>& warnings) {
    // Before reading: a file past glTF's 4 GiB limit is not read into memory to be refused.
    requireReadableFile(path, "glTF");
    std::error_code sizeError;
    const std::uintmax_t size = std::filesystem::file_size(path, sizeError);
    if (!sizeError && size > std::uintmax_t(UINT32_MAX)) throw fileError(path, "larger than 4 GiB, the glTF limit");
    const std::string bytes = readTextFile(path, "glTF");
    std::string folder = std::filesystem::path(path).parent_path().string();
    if (folder.empty()) folder = ".";
    return parseGltf(bytes, path, folder, warnings);
}

}  // namespace celray
