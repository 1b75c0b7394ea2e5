#include "toon/raster/toon_model_uniforms.hpp"

#include <string>
#include <vector>

namespace celray::raster {

namespace {

const char* glslType(FieldType type) {
    switch (type) {
        case FieldType::Float: return "float";
        case FieldType::Bool: return "bool";
        case FieldType::Color:
        case FieldType::Vec3: return "vec3";
        default: return "int";  // Int, and an Enum's value
    }
}

// "    float threshold;\n" for every uniform field of the table.
template <class T, std::size_t N>
std::string glslMembers(const std::array<Field<T>, N>& table) {
    std::string text;
    for (const Field<T>& f : table)
        if (f.uniform) text += std::string("    ") + glslType(f.type) + " " + f.key + ";\n";
    return text;
}

// Sets prefix + key for every uniform field of the table.
template <class T, std::size_t N>
void setMembers(const UniformWriter& u, const std::string& prefix, const std::array<Field<T>, N>& table, const T& object) {
    for (const Field<T>& f : table) {
        if (!f.uniform) continue;
        const std::string name = prefix + f.key;
        if (f.number) u.set(name.c_str(), object.*f.number);
        else if (f.integer) u.set(name.c_str(), object.*f.integer);
        else if (f.flag) u.set(name.c_str(), object.*f.flag ? 1 : 0);
        else if (f.vector) u.set(name.c_str(), object.*f.vector);
        else if (f.getChoice) u.set(name.c_str(), f.getChoice(object));
    }
}

}  // namespace

std::string toonModelUniformDeclaration() {
    // The bands and the ramp are lists, not fields: their arrays are sized by the C++ limits
    // (CELRAY_MAX_TOON_BANDS, CELRAY_MAX_RAMP_TEXELS), and toon.frag clamps the counts to them.
    return "struct CelrayHighlight {\n" + glslMembers(kHighlightFields) + "};\nstruct CelrayRim {\n" + glslMembers(kRimFields) +
           "};\nstruct CelrayToonModel {\n"
           "    int bandCount;\n"
           "    float bandAbove[CELRAY_MAX_TOON_BANDS];\n"
           "    bool bandHasColor[CELRAY_MAX_TOON_BANDS];\n"
           "    vec3 bandColors[CELRAY_MAX_TOON_BANDS];\n"
           "    float bandLevel[CELRAY_MAX_TOON_BANDS];\n"
           "    int rampSize;  // 0: bands\n"
           "    vec3 rampTexels[CELRAY_MAX_RAMP_TEXELS];\n" +
           glslMembers(kToonModelFields) + "    CelrayHighlight highlight;\n    CelrayRim rim;\n};\nuniform CelrayToonModel model;\n";
}

void setToonModelUniforms(const UniformWriter& u, const ToonPreset& toon) {
    if (toon.model) setToonModelUniforms(u, *toon.model);
}

void setToonModelUniforms(const UniformWriter& u, const ToonModel& m) {
    if (!u.has("model.softness")) return;
    std::vector<float> above, level;
    std::vector<int> hasColor;
    std::vector<glm::vec3> colors;
    for (const ToonModelBand& band : m.bands) {
        above.push_back(band.above);
        level.push_back(band.level);
        hasColor.push_back(band.hasColor ? 1 : 0);
        colors.push_back(band.color);
    }
    u.set("model.bandCount", int(m.bands.size()));
    u.setArray("model.bandAbove", above);
    u.setArray("model.bandLevel", level);
    u.setArray("model.bandHasColor", hasColor);
    u.setArray("model.bandColors", colors);
    u.set("model.rampSize", int(m.ramp.size()));
    u.setArray("model.rampTexels", m.ramp);
    setMembers(u, "model.", kToonModelFields, m);
    setMembers(u, "model.highlight.", kHighlightFields, m.highlight);
    setMembers(u, "model.rim.", kRimFields, m.rim);
}

}  // namespace celray::raster
