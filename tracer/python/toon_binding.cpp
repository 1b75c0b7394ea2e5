// celray.Toon, the scene file's "toon" block, and the blocks of its general model: celray.Band,
// celray.Highlight and celray.Rim. Toon wraps the C++ ToonPreset itself; everything given to it is
// written as the block's JSON and read by the library's toon reader (readToonBlock), so a setting
// means what the same key means in a file (a preset's keys overridden key by key) and a bad one is
// refused with the file's message. The model's blocks keep their keys as given until then. Every
// keyword, property and docstring of a key comes from the field tables (celray/toon_model.hpp,
// celray/toon_preset.hpp): the Python name is the key in snake_case, so a field declared there is
// a keyword here without a line of its own.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <celray/scene_file.hpp>
#include <celray/toon_preset.hpp>
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_keys.hpp"
#include "tracer/python/schema_fields.hpp"
#include "tracer/python/scene_settings.hpp"

namespace celray::python {

namespace {

struct Band : KeyBlock {};
struct Highlight : KeyBlock {};
struct Rim : KeyBlock {};

// One keyword of a block: its Python name, its scene-file key, its docstring.
struct BlockKey {
    std::string name;
    std::string key;
    std::string doc;
};

// The block's keywords from its field table, in the table's order with "enabled" last (where the
// positional arguments have always had it).
template <class T, std::size_t N>
std::vector<BlockKey> tableKeys(const std::array<Field<T>, N>& table) {
    std::vector<BlockKey> keys;
    std::vector<BlockKey> enabled;
    for (const Field<T>& f : table) {
        if (f.role == FieldRole::Derived) continue;
        (std::string(f.key) == "enabled" ? enabled : keys).push_back({snakeCase(f.key), f.key, fieldDoc(f)});
    }
    keys.insert(keys.end(), enabled.begin(), enabled.end());
    return keys;
}

std::string keyNames(const std::vector<BlockKey>& keys) {
    std::string names;
    for (const BlockKey& k : keys) names += std::string(names.empty() ? "" : ", ") + k.name;
    return names;
}

// A block class: Block(*args, **kwargs) takes its keys by position (in the table's order) or by
// name; each is a property, None when not given. Nothing is checked until a Toon reads it.
template <class Block, class T, std::size_t N>
void bindBlock(py::module_& m, const char* name, const std::string& about, const std::array<Field<T>, N>& table, const T& defaults) {
    const std::vector<BlockKey> keys = tableKeys(table);
    // The signature and the defaults, from the table and the struct.
    std::string signature, defaultsText;
    for (const BlockKey& k : keys) {
        signature += (signature.empty() ? "" : ", ") + k.name + "=None";
        for (const Field<T>& f : table)
            if (k.key == f.key && f.role == FieldRole::Key)
                defaultsText += (defaultsText.empty() ? "" : ", ") + k.name + " " + defaultText(f, defaults);
    }
    const std::string doc = about + "\n\n" + name + "(" + signature + ")\nDefaults: " + defaultsText + ".";
    py::class_<Block, KeyBlock> cls(m, name, doc.c_str());  // pybind11 copies the docstring
    const std::string className = name;
    cls.def(py::init([keys, className](const py::args& args, const py::kwargs& kwargs) {
        if (args.size() > keys.size())
            throw py::type_error(className + "() takes at most " + std::to_string(keys.size()) + " positional arguments (" + keyNames(keys) + ")");
        Block block;
        for (std::size_t i = 0; i < args.size(); ++i)
            if (!args[i].is_none()) block.keys[keys[i].key.c_str()] = args[i];
        for (const auto& item : kwargs) {
            const std::string given = item.first.cast<std::string>();
            const BlockKey* known = nullptr;
            for (const BlockKey& k : keys)
                if (given == k.name) known = &k;
            if (!known) throw py::type_error(className + "() got an unexpected keyword argument '" + given + "' (known: " + keyNames(keys) + ")");
            if (block.keys.contains(known->key)) throw py::type_error(className + "() got two values for '" + given + "'");
            if (!item.second.is_none()) block.keys[known->key.c_str()] = item.second;
        }
        return block;
    }));
    for (const BlockKey& k : keys) {
        const std::string key = k.key;
        cls.def_property(
            k.name.c_str(), [key](const Block& b) { return b.keys.contains(key) ? py::object(b.keys[key.c_str()]) : py::object(py::none()); },
            [key](Block& b, const py::object& value) {
                b.keys = copied(b.keys);  // its own dict: a copy of the block keeps what it had
                if (value.is_none()) {
                    if (b.keys.contains(key)) PyDict_DelItemString(b.keys.ptr(), key.c_str());
                } else {
                    b.keys[key.c_str()] = value;
                }
            },
            k.doc.c_str());
    }
    cls.def("__repr__", [keys, className](const Block& b) {
        std::string text = "celray." + className + "(";
        bool first = true;
        for (const BlockKey& k : keys) {
            if (!b.keys.contains(k.key)) continue;
            text += std::string(first ? "" : ", ") + k.name + "=" + py::repr(py::object(b.keys[k.key.c_str()])).cast<std::string>();
            first = false;
        }
        return text + ")";
    });
}

// The block's generically read keys (not "enabled": a block that is off reads back as None).
template <class T, std::size_t N>
void putFields(KeyBlock& block, const std::array<Field<T>, N>& table, const T& object) {
    for (const Field<T>& f : table)
        if (f.role == FieldRole::Key && std::string(f.key) != "enabled") block.keys[f.key] = fieldValue(f, object);
}

// A colour of its own or the other key (a band's level, a highlight's multiplier), as the file says it.
void colorOrOther(KeyBlock& block, bool hasColor, const glm::vec3& color, const char* other) {
    if (!hasColor) return;
    if (block.keys.contains(other)) PyDict_DelItemString(block.keys.ptr(), other);
    block.keys["color"] = fromVec3(color);
}

Band bandOf(const ToonModelBand& band) {
    Band b;
    putFields(b, kBandFields, band);
    colorOrOther(b, band.hasColor, band.color, "level");
    return b;
}

py::object highlightOf(const ToonHighlight& h) {
    if (!h.enabled) return py::none();
    Highlight out;
    putFields(out, kHighlightFields, h);
    colorOrOther(out, h.hasColor, h.color, "multiplier");
    return py::cast(out);
}

py::object rimOf(const ToonRim& r) {
    if (!r.enabled) return py::none();
    Rim out;
    putFields(out, kRimFields, r);
    return py::cast(out);
}

// Reads the toon block `keys` over `toon`: the one way every Toon setting is made.
void readToonKeys(ToonPreset& toon, const py::dict& keys) {
    const std::string json = sceneJson(keys, "Toon", "");
    readSetting([&] { readToonBlock(json, toon, "Toon", ""); });
}

void setToonKey(ToonPreset& toon, const char* key, const py::object& value) {
    py::dict keys;
    keys[key] = value;
    readToonKeys(toon, keys);
}

// A block key a Toon turns off with {"enabled": false} when set to None (highlight, rim).
void setToonBlock(ToonPreset& toon, const char* key, const py::object& value) {
    if (!value.is_none()) return setToonKey(toon, key, value);
    py::dict off;
    off["enabled"] = false;
    setToonKey(toon, key, off);
}

// shadowColor / shadowTint: None clears that one (a file cannot say "none"; the preset's is kept
// until another is given), anything else is read as the key.
void setShadow(ToonPreset& toon, const char* key, ShadowColorMode mode, const py::object& value) {
    if (!value.is_none()) return setToonKey(toon, key, value);
    if (toon.model && toon.model->shadowMode == mode) toon.model->shadowMode = ShadowColorMode::None;
}

void bindBlocks(py::module_& m) {
    py::class_<KeyBlock>(m, "SceneKeys", R"(The base of celray.Band, Highlight and Rim: the keys of one scene-file block, given by keyword
(snake_case of the file's keys) and kept as given; a celray.Toon reads them with the scene file's
own reader. A dict with the file's own keys is accepted wherever one of these is.)")
        .def("scene_keys", [](const KeyBlock& b) { return copied(b.keys); }, "The block as the scene file writes it: a dict of its keys.");
    bindBlock<Band>(m, "Band", R"(One band of the general toon model (the toon block's "bands" entries): every intensity above
`above` (up to the next band's) shades flat with `color`, or with ambient + diffuse * `level`.
Give exactly one of color and level. Bands go from dark to bright, the first above 0.)",
                    kBandFields, ToonModelBand{});
    bindBlock<Highlight>(m, "Highlight", R"(The general model's highlight (the toon block's "highlight"): where the intensity is above
`threshold` (blended over `softness`) the colour becomes `color`, or the band colour times
`multiplier` (give one of the two). None leaves a key to what it was (the preset's) or its default.)",
                         kHighlightFields, ToonHighlight{});
    bindBlock<Rim>(m, "Rim", R"(The general model's rim light (the toon block's "rim"): where N.V is at or under `threshold`
(blended over `width`) the colour becomes `color`. None leaves a
key to what it was (the preset's) or its default.)",
                   kRimFields, ToonRim{});
}

}  // namespace

void bindToon(py::module_& m) {
    bindBlocks(m);
    // Toon's keywords: the toon block's keys (the preset's table, then the model's), snake_case.
    std::vector<BlockKey> keywords = tableKeys(kToonPresetFields);
    keywords.erase(keywords.begin());  // preset: the one positional argument
    for (const BlockKey& k : tableKeys(kToonModelFields)) keywords.push_back(k);
    std::string signature = "Toon(preset=\"seed\"";
    for (const BlockKey& k : keywords) signature += ", " + k.name + "=None";
    const std::string doc = R"(The toon look: the scene file's "toon" block, a preset and the keys that override it.

)" + signature + R"()
Each keyword is the block's key in snake_case, read by the scene file's own reader: None keeps the
preset's value, anything else means what the key means in a file (scenes/README.md, "toon" and
"The general toon model"), and a bad value raises celray.SettingError with the file's message.
bands (a list of celray.Band), ramp (an image file), softness, shadow_color or shadow_tint,
highlight (celray.Highlight), rim (celray.Rim) and ao (a dict, stepped ambient occlusion) are the general toon model: any of them turns it
on, over the preset's (cel and soft have one). Presets: celray.presets().)";
    py::class_<ToonPreset> toon(m, "Toon", doc.c_str());
    toon.def(py::init([keywords](const std::string& preset, const py::kwargs& kwargs) {
                 py::dict keys;
                 keys["preset"] = py::str(preset);
                 for (const auto& item : kwargs) {
                     const std::string given = item.first.cast<std::string>();
                     const BlockKey* known = nullptr;
                     for (const BlockKey& k : keywords)
                         if (given == k.name) known = &k;
                     if (!known) throw py::type_error("Toon() got an unexpected keyword argument '" + given + "' (known: preset, " + keyNames(keywords) + ")");
                     if (!item.second.is_none()) keys[known->key.c_str()] = item.second;
                 }
                 ToonPreset t;
                 readToonKeys(t, keys);
                 return t;
             }),
             py::arg("preset") = "seed");
    toon.def_readonly("preset", &ToonPreset::name, "The preset the numbers started from.");
    // The preset's numbers, its line flag and its lighting mode, each set through the reader.
    for (const Field<ToonPreset>& f : kToonPresetFields) {
        if (f.role != FieldRole::Key) continue;
        const std::string key = f.key;
        std::string help = std::string(f.doc) + "." + rangeDoc(f.range);
        help[0] = char(std::toupper(static_cast<unsigned char>(help[0])));
        toon.def_property(
            snakeCase(f.key).c_str(), [f](const ToonPreset& t) { return fieldValue(f, t); },
            [key](ToonPreset& t, const py::object& v) { setToonKey(t, key.c_str(), v); }, help.c_str());
    }
    toon.def_property_readonly("general_model", [](const ToonPreset& t) { return t.model.has_value(); },
                               "True when the general toon model shades (any of its keys given, or the cel and soft presets); "
                               "False: the seed's computation with the numbers above.");
    toon.def_property_readonly("feature_lines", [](const ToonPreset& t) { return t.featureLines; },
                               "True for a preset that draws feature lines (cel): a scene file turns its lines on with it; "
                               "in Python set scene.lines = True.");
    toon.def_property(
        "bands",
        [](const ToonPreset& t) -> py::object {
            if (!t.model || usesRamp(*t.model)) return py::none();
            py::list bands;
            for (const ToonModelBand& band : t.model->bands) bands.append(py::cast(bandOf(band)));
            return std::move(bands);
        },
        [](ToonPreset& t, const py::object& v) { setToonKey(t, "bands", v); },
        "The general model's bands, dark to bright, as celray.Band (None when the model is off or shades from a ramp). "
        "Setting them (celray.Band or dicts) replaces a ramp.");
    toon.def_property(
        "ramp", [](const ToonPreset& t) { return !t.model || t.model->rampPath.empty() ? py::object(py::none()) : py::object(py::str(t.model->rampPath)); },
        [](ToonPreset& t, const py::object& v) { setToonKey(t, "ramp", v); },
        "A 1-D image file (N x 1 or 1 x N, N <= 256) indexed by intensity instead of bands, or None; read once, when set.");
    toon.def_property(
        "softness", [](const ToonPreset& t) { return t.model ? t.model->softness : ToonModel{}.softness; }, [](ToonPreset& t, const py::object& v) { setToonKey(t, "softness", v); },
        "Blend width in intensity across each band edge, in [0, 1], at most the gap between two edges.");
    toon.def_property(
        "shadow_color",
        [](const ToonPreset& t) { return t.model && t.model->shadowMode == ShadowColorMode::Color ? py::object(fromVec3(t.model->shadowColor)) : py::object(py::none()); },
        [](ToonPreset& t, const py::object& v) { setShadow(t, "shadowColor", ShadowColorMode::Color, v); },
        "The colour of the lowest band and of shadowed points (3 numbers), or None.");
    toon.def_property(
        "shadow_tint",
        [](const ToonPreset& t) { return t.model && t.model->shadowMode == ShadowColorMode::Tint ? py::object(fromVec3(t.model->shadowColor)) : py::object(py::none()); },
        [](ToonPreset& t, const py::object& v) { setShadow(t, "shadowTint", ShadowColorMode::Tint, v); },
        "The same as diffuse x tint (3 numbers), or None; one of shadow_color and shadow_tint.");
    toon.def_property(
        "highlight", [](const ToonPreset& t) { return t.model ? highlightOf(t.model->highlight) : py::object(py::none()); },
        [](ToonPreset& t, const py::object& v) { setToonBlock(t, "highlight", v); },
        "The stylized highlight as a celray.Highlight, or None (none). Setting one overrides the current one key by key.");
    toon.def_property(
        "rim", [](const ToonPreset& t) { return t.model ? rimOf(t.model->rim) : py::object(py::none()); },
        [](ToonPreset& t, const py::object& v) { setToonBlock(t, "rim", v); },
        "The rim light as a celray.Rim, or None (none). Setting one overrides the current one key by key.");
    toon.def_property(
        "ao",
        [](const ToonPreset& t) -> py::object {
            if (!t.model || !t.model->ao.enabled) return py::none();
            const ToonAmbientOcclusion& ao = t.model->ao;
            py::dict out;  // the scene file's keys (toon.ao)
            out["enabled"] = true;
            out["distance"] = ao.distance;
            out["samples"] = ao.samples;
            out["steps"] = ao.steps;
            out["threshold"] = ao.threshold;
            out["strength"] = ao.strength;
            return std::move(out);
        },
        [](ToonPreset& t, const py::object& v) { setToonBlock(t, "ao", v); },
        "Stepped ambient occlusion (traced only) as a dict of the scene file's toon.ao keys, or None (off). "
        "Setting a dict overrides the current one key by key.");
    toon.def("__repr__", [](const ToonPreset& t) {
        return "celray.Toon(preset=" + py::repr(py::str(t.name)).cast<std::string>() + ", lighting='" + lightingModeName(t.lighting) + "'" +
               (t.model ? ", general_model=True" : "") + ")";
    });
    m.def(
        "presets",
        [] {
            std::vector<std::string> names;
            for (const ToonPreset& p : builtinPresets()) names.push_back(p.name);
            return names;
        },
        "The names of the built-in toon presets, the seed's first.");
}

}  // namespace celray::python
