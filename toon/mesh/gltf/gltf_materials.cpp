// glTF's metallic-roughness materials to celray's toon materials.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <celray/error.hpp>
#include "toon/mesh/gltf/gltf_content.hpp"
#include "toon/mesh/gltf/gltf_files.hpp"

namespace celray {

namespace {

TextureWrap wrapOf(int mode) {
    if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::Clamp;
    if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::Mirror;
    return TextureWrap::Repeat;
}

float channel(const std::vector<double>& values, std::size_t i, float fallback) {
    return i < values.size() && std::isfinite(values[i]) ? float(values[i]) : fallback;
}

// Percent-escapes in a relative URI ("my%20texture.png") name the file with the plain characters.
std::string decodeUri(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        const auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
        if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
            out += char(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// The base colour texture as a reference: an external image by its path next to the glTF file,
// an embedded one (buffer view or data URI) by its bytes and a name "<file>#image<N>".
TextureRef textureOf(const tinygltf::Model& model, int textureIndex, const std::string& name, std::string& note) {
    TextureRef ref;
    if (textureIndex < 0 || std::size_t(textureIndex) >= model.textures.size()) {
        note = "texture " + std::to_string(textureIndex) + " does not exist (ignored)";
        return ref;
    }
    const tinygltf::Texture& texture = model.textures[std::size_t(textureIndex)];
    if (texture.source < 0 || std::size_t(texture.source) >= model.images.size()) {
        const bool other = !texture.extensions.empty();
        note = other ? "texture " + std::to_string(textureIndex) + " has only an image of extension " + echoed(texture.extensions.begin()->first) + " (ignored)"
                     : "texture " + std::to_string(textureIndex) + " has no image (ignored)";
        return ref;
    }
    const tinygltf::Image& image = model.images[std::size_t(texture.source)];
    if (texture.sampler >= 0 && std::size_t(texture.sampler) < model.samplers.size()) {
        ref.wrapS = wrapOf(model.samplers[std::size_t(texture.sampler)].wrapS);
        ref.wrapT = wrapOf(model.samplers[std::size_t(texture.sampler)].wrapT);
    }
    if (!image.uri.empty()) {
        // Only the model's folder and the folders under it, as for buffers (a downloaded model
        // must not show celray's user a file of theirs as a texture).
        const std::string relative = decodeUri(image.uri);
        std::string folder = std::filesystem::path(name).parent_path().string();
        if (folder.empty()) folder = ".";
        const std::string outside = outsideFolderReason(folder, relative);
        if (!outside.empty())
            throw fileError(name, "image " + std::to_string(texture.source) + "'s uri \"" + echoed(image.uri) + "\" " + outside +
                                      "; celray reads a glTF file's buffers and images from its folder and the folders under it");
        ref.path = (std::filesystem::path(name).parent_path() / relative).lexically_normal().string();
        note = "base colour texture " + echoed(ref.path);
    } else if (!image.image.empty()) {
        ref.path = name + "#image" + std::to_string(texture.source);
        ref.encoded = std::make_shared<const std::vector<unsigned char>>(image.image);
        note = "base colour texture " + echoed(ref.path) + " (embedded, " + std::to_string(image.image.size()) + " bytes" +
               (image.mimeType.empty() ? "" : ", " + echoed(image.mimeType)) + ")";
    } else {
        note = "texture " + std::to_string(textureIndex) + "'s image has no data (ignored)";
    }
    return ref;
}

}  // namespace

void readGltfMaterials(const tinygltf::Model& model, const std::string& name, GltfContent& out) {
    std::vector<std::string> unusedInputs;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& g = model.materials[i];
        Material m;
        const auto& pbr = g.pbrMetallicRoughness;
        m.diffuseColor = glm::vec3(channel(pbr.baseColorFactor, 0, 1.0f), channel(pbr.baseColorFactor, 1, 1.0f), channel(pbr.baseColorFactor, 2, 1.0f));
        // The seed's ambient term is a darker share of the surface colour; keep that proportion.
        m.ambientColor = m.diffuseColor * 0.125f;
        m.emissionColor = glm::vec3(channel(g.emissiveFactor, 0, 0.0f), channel(g.emissiveFactor, 1, 0.0f), channel(g.emissiveFactor, 2, 0.0f));
        m.opacity = channel(pbr.baseColorFactor, 3, 1.0f);
        std::string note;
        if (pbr.baseColorTexture.index >= 0) {
            m.diffuseTexture = textureOf(model, pbr.baseColorTexture.index, name, note);
            if (pbr.baseColorTexture.texCoord != 0) note += " (reads TEXCOORD_" + std::to_string(pbr.baseColorTexture.texCoord) + "; celray uses TEXCOORD_0)";
            if (pbr.baseColorTexture.extensions.count("KHR_texture_transform")) note += " (KHR_texture_transform ignored)";
        }
        // What the toon model has no use for, read so the user is told.
        std::vector<std::string> unused;
        if (pbr.metallicFactor != 1.0 || pbr.roughnessFactor != 1.0 || pbr.metallicRoughnessTexture.index >= 0) unused.push_back("metallic/roughness");
        if (g.normalTexture.index >= 0) unused.push_back("normal texture");
        if (g.occlusionTexture.index >= 0) unused.push_back("occlusion texture");
        if (g.emissiveTexture.index >= 0) unused.push_back("emissive texture");
        if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty()) unused.push_back("alpha mode " + echoed(g.alphaMode));
        for (const auto& extension : g.extensions) unused.push_back(echoed(extension.first));
        for (const std::string& u : unused)
            if (std::find(unusedInputs.begin(), unusedInputs.end(), u) == unusedInputs.end()) unusedInputs.push_back(u);
        std::string unusedText;
        for (const std::string& u : unused) unusedText += (unusedText.empty() ? "" : ", ") + u;
        if (!unusedText.empty()) note += (note.empty() ? "" : "; ") + std::string("unused by the toon model: ") + unusedText;
        out.materials.push_back(m);
        out.materialNames.push_back(g.name.empty() ? "material " + std::to_string(i) : g.name);
        out.materialNotes.push_back(note);
    }
    if (!unusedInputs.empty()) {
        std::string text;
        for (const std::string& u : unusedInputs) text += (text.empty() ? "" : ", ") + u;
        out.warnings.push_back(name + ": material inputs the toon model does not use (ignored): " + text);
    }
}

}  // namespace celray
