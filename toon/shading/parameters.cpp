#include <celray/parameters.hpp>

#include <celray/lights.hpp>
#include <celray/lines.hpp>
#include <celray/scene.hpp>
#include <celray/toon_model.hpp>
#include <celray/toon_preset.hpp>

namespace celray {

namespace {

// The table's keys under `block` ("toon.rim"), defaults from `defaults`; `uniformPrefix` names the
// GLSL uniform of a uniform field ("model.rim." for toon.frag's struct, "" for the seed's own).
template <class T, std::size_t N>
void addTable(std::vector<Parameter>& out, const std::string& block, const std::array<Field<T>, N>& table, const T& defaults,
              const std::string& uniformPrefix, bool everyNumberIsUniform = false) {
    for (const Field<T>& f : table) {
        if (f.role == FieldRole::Derived) continue;
        Parameter p;
        p.key = block + "." + f.key;
        p.type = f.type;
        p.range = f.range;
        p.unit = f.unit;
        p.doc = f.doc;
        p.custom = f.role == FieldRole::Custom;
        if (f.number) p.defaultValue = double(defaults.*f.number);
        else if (f.integer) p.defaultValue = double(defaults.*f.integer);
        else if (f.flag) p.defaultValue = defaults.*f.flag;
        else if (f.vector) p.defaultValue = defaults.*f.vector;
        else if (f.getChoice) p.defaultValue = std::string(f.choices[f.getChoice(defaults)]);
        for (int i = 0; i < f.choiceCount; ++i) p.choices.emplace_back(f.choices[i]);
        if (f.uniform || (everyNumberIsUniform && f.number)) p.uniform = uniformPrefix + f.key;
        if (f.type == FieldType::Block || f.type == FieldType::List) p.range = FieldRange{};
        out.push_back(std::move(p));
    }
}

// The general model's keys an object's or a material's "toon" block may set (kToonOverrideKeys),
// under `block` ("objects[].toon"); no uniforms of their own (the model's uniforms, set per draw).
void addToonOverrides(std::vector<Parameter>& out, const std::string& block) {
    std::vector<Parameter> model;
    addTable(model, block, kToonModelFields, ToonModel{}, "");
    for (Parameter& p : model)
        for (const char* key : kToonOverrideKeys)
            if (p.key == block + "." + key) out.push_back(std::move(p));
    addTable(model, block + ".highlight", kHighlightFields, ToonHighlight{}, "");
    addTable(model, block + ".rim", kRimFields, ToonRim{}, "");
    for (Parameter& p : model) {
        if (p.key.find('.', block.size() + 1) == std::string::npos) continue;  // the model's own keys: taken above
        out.push_back(std::move(p));
    }
    for (Parameter& p : out)
        if (p.key.rfind(block + ".", 0) == 0) p.uniform.clear();
}

Parameter& findIn(std::vector<Parameter>& list, const std::string& key) {
    for (Parameter& p : list)
        if (p.key == key) return p;
    return list.front();
}

std::vector<Parameter> allParameters() {
    std::vector<Parameter> list;
    const ToonPreset seed;
    addTable(list, "toon", kToonPresetFields, seed, "", true);
    for (Parameter& p : list) {
        if (p.key != "toon.preset") continue;
        for (const ToonPreset& preset : builtinPresets()) p.choices.push_back(preset.name);
        p.defaultValue = std::string("seed");
    }
    findIn(list, "toon.lighting").uniform = "pointLighting";
    addTable(list, "toon", kToonModelFields, ToonModel{}, "model.");
    addTable(list, "toon.bands[]", kBandFields, ToonModelBand{}, "model.band");
    for (Parameter& p : list) if (p.key.rfind("toon.bands[].", 0) == 0) p.uniform.clear();
    addTable(list, "toon.highlight", kHighlightFields, ToonHighlight{}, "model.highlight.");
    addTable(list, "toon.rim", kRimFields, ToonRim{}, "model.rim.");
    addTable(list, "toon.ao", kAmbientOcclusionFields, ToonAmbientOcclusion{}, "");
    addTable(list, "lights[]", kLightFields, Light{}, "");
    addTable(list, "lines", kLineFields, LineStyle{}, "");
    // Styles per object and per material (scenes/README.md): an object's own "lines" block takes
    // the lines table above; a material's, and either's "toon" block, are declared here.
    addToonOverrides(list, "objects[].toon");
    addTable(list, "materials[].lines", kLineFields, LineStyle{}, "");
    addToonOverrides(list, "materials[].toon");
    addTable(list, "image", kImageFields, ImageSettings{}, "");
    addTable(list, "image.filter", kFilterFields, PixelFilter{}, "");
    return list;
}

}  // namespace

const std::vector<Parameter>& parameters() {
    static const std::vector<Parameter> list = allParameters();
    return list;
}

const Parameter* findParameter(const std::string& key) {
    for (const Parameter& p : parameters())
        if (p.key == key) return &p;
    return nullptr;
}

const char* fieldTypeName(FieldType type) {
    switch (type) {
        case FieldType::Float: return "float";
        case FieldType::Int: return "int";
        case FieldType::Bool: return "bool";
        case FieldType::Color: return "color";
        case FieldType::Vec3: return "vec3";
        case FieldType::Enum: return "enum";
        case FieldType::String: return "string";
        case FieldType::List: return "list";
        default: return "block";
    }
}

}  // namespace celray
