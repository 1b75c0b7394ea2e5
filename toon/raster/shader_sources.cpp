#include "toon/raster/shader_sources.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <regex>
#include <sstream>
#include <string_view>

#include "toon/raster/embedded_shaders.hpp"
#include "toon/raster/toon_model_uniforms.hpp"
#include <celray/image_file.hpp>
#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"
#include "toon/base/input_file.hpp"

namespace celray::raster {


namespace {

// The built-in shaders' shared parts (shaders/*.glsl): a line `#include "NAME"` becomes the
// snippet's text, followed by a #line directive so the compiler's messages still give the
// including file's own line numbers. GLSL 3.30 has no include of its own. A --raster-shaders
// file may include them too (it may start as a copy of toon.frag).
std::string withSnippets(const std::string& text, const std::string& source) {
    static const std::pair<const char*, const char*> kSnippets[] = {{"key_light.glsl", embedded::key_light_glsl},
                                                                     {"fill_lights.glsl", embedded::fill_lights_glsl}};
    const std::string directive = "#include \"";
    std::string out;
    out.reserve(text.size() * 2);
    int line = 0;  // of the including file
    for (std::size_t begin = 0; begin < text.size();) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        const std::string_view current(text.data() + begin, end - begin);
        ++line;
        begin = end + 1;
        if (current.compare(0, directive.size(), directive) != 0) {
            out.append(current).push_back('\n');
            continue;
        }
        const std::string_view rest = current.substr(directive.size());
        const std::string name(rest.substr(0, rest.find('"')));
        const char* snippet = nullptr;
        for (const auto& [known, body] : kSnippets)
            if (name == known) snippet = body;
        if (!snippet) throw fileError(source, "#include \"" + name + "\": the shaders can include key_light.glsl and fill_lights.glsl only");
        // #line N numbers the line after it: the one after the #include.
        out.append(snippet).append("#line " + std::to_string(line + 1) + "\n");
    }
    return out;
}

// toon.frag as one variant: its #defines, and the C++ limits its arrays are sized for, go after
// #version, then a #line so the compiler's messages keep the file's own line numbers.
ShaderSource toonShader(std::initializer_list<const char*> variant) {
    std::string head = "#define CELRAY_MAX_TOON_BANDS " + std::to_string(kMaxToonBands) + "\n#define CELRAY_MAX_RAMP_TEXELS " +
                       std::to_string(kMaxRampTexels) + "\n";
    std::string defines;  // for the program's name in messages
    for (const char* define : variant) {
        head += std::string("#define ") + define + " 1\n";
        defines += (defines.empty() ? "" : ", ") + std::string(define);
        // The model's uniform struct, generated from its field tables (toon_model_uniforms.cpp).
        if (std::string_view(define) == "GENERAL_MODEL") head += toonModelUniformDeclaration();
    }
    const std::string name = "built-in toon.frag" + (defines.empty() ? std::string() : " (" + defines + ")");
    std::string text = withSnippets(embedded::toon_frag, "built-in toon.frag");
    text.insert(text.find('\n') + 1, head + "#line 2\n");
    return {name, text};
}

}  // namespace

bool isSeedShading(const ToonPreset& preset) {
    // phong.frag's literals are the default ToonPreset's numbers (the "seed" preset), as GLSL reads
    // them (float constants); every table field must match for the seed's own shader to stand in.
    static const ToonPreset seed{};
    return !preset.model && preset.lighting == LightingMode::Seed && preset.silhouetteLine && fieldsEqual(kToonPresetFields, preset, seed);
}

ShaderPair builtinShaders(const ToonPreset& preset, bool beyondSeedLight) {
    ShaderPair pair;
    pair.vertex = {"built-in phong.vert", embedded::phong_vert};
    // The seed's phong.frag has one light as the seed draws it; fill lights and a scaling key light
    // need toon.frag's uniforms.
    if (preset.model)
        pair.fragment = toonShader({"GENERAL_MODEL"});
    else if (isSeedShading(preset) && !beyondSeedLight)
        pair.fragment = {"built-in phong.frag", embedded::phong_frag};
    else
        pair.fragment = toonShader({});
    return pair;
}

ShaderSource texturedFragmentShader(const ToonPreset& preset) {
    return preset.model ? toonShader({"TEXTURED", "GENERAL_MODEL"}) : toonShader({"TEXTURED"});
}

ShaderPair loadShaderFolder(const std::string& folder) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw fileError(folder, "--raster-shaders needs a folder holding phong.vert and phong.frag");
    const std::string vertex = (std::filesystem::path(folder) / "phong.vert").string();
    const std::string fragment = (std::filesystem::path(folder) / "phong.frag").string();
    ShaderPair pair;
    pair.vertex = {vertex, readTextFile(vertex, "shader")};
    pair.fragment = {fragment, withSnippets(readTextFile(fragment, "shader"), fragment)};
    return pair;
}

ShaderSource probeFragmentShader() { return toonShader({"PROBE"}); }

bool declaresSeedOutputs(const ShaderSource& vertex) {
    // Comments out first (a commented-out declaration declares nothing)...
    const std::string code = std::regex_replace(vertex.text, std::regex(R"(//[^\n]*|/\*[\s\S]*?\*/)"), " ");
    // ...then "out", anything but the end of a declaration, and the name as a whole word.
    for (const char* name : {"fragPosition", "fragNormal", "lightVSPosition"})
        if (!std::regex_search(code, std::regex(std::string(R"(\bout\b[^;]*\b)") + name + R"(\b)"))) return false;
    return true;
}

std::vector<std::string> seedShadersThatDiffer(const std::string& folder) {
    std::vector<std::string> differ;
    for (const auto& [name, text] : {std::pair{"phong.vert", embedded::phong_vert}, std::pair{"phong.frag", embedded::phong_frag}}) {
        const std::string path = (std::filesystem::path(folder) / name).string();
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) continue;
        try {
            if (readTextFile(path, "shader") == text) continue;
        } catch (const Error&) {
        }
        differ.push_back(path);
    }
    return differ;
}

void writeSeedShaders(const std::string& folder) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) throw fileError(folder, "is not an existing folder");
    writeTextFile((std::filesystem::path(folder) / "phong.vert").string(), embedded::phong_vert);
    writeTextFile((std::filesystem::path(folder) / "phong.frag").string(), embedded::phong_frag);
}

}  // namespace celray::raster
