// celray.Toon, the scene file's "toon" block, and the blocks of its general model: celray.Band,
// celray.Highlight and celray.Rim. Toon wraps the C++ ToonPreset itself; everything given to it is
// written as the block's JSON and read by the library's toon reader (readToonBlock), so a setting
// means what the same key means in a file (a preset's keys overridden key by key) and a bad one is
// refused with the file's message. The model's blocks keep their keys as given until then.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <celray/scene_file.hpp>
#include <celray/toon_preset.hpp>
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_keys.hpp"
#include "tracer/python/scene_settings.hpp"

namespace celray::python {

namespace {

struct Band : KeyBlock {};
struct Highlight : KeyBlock {};
struct Rim : KeyBlock {};

// One keyword of a block: its Python name, its scene-file key, its docstring.
struct BlockKey {
    const char* name;
    const char* key;
    const char* doc;
};

std::string keyNames(const std::vector<BlockKey>& keys) {
    std::string names;
    for (const BlockKey& k : keys) names += std::string(names.empty() ? "" : ", ") + k.name;
    return names;
}

// A block class: Block(*args, **kwargs) takes its keys by position (in the table's order) or by
// name; each is a property, None when not given. Nothing is checked until a Toon reads it.
template <class Block>
void bindBlock(py::module_& m, const char* name, const char* doc, const std::vector<BlockKey>& keys) {
    py::class_<Block, KeyBlock> cls(m, name, doc);
    const std::string className = name;
    cls.def(py::init([keys, className](const py::args& args, const py::kwargs& kwargs) {
        if (args.size() > keys.size())
            throw py::type_error(className + "() takes at most " + std::to_string(keys.size()) + " positional arguments (" + keyNames(keys) + ")");
        Block block;
        for (std::size_t i = 0; i < args.size(); ++i)
            if (!args[i].is_none()) block.keys[keys[i].key] = args[i];
        for (const auto& item : kwargs) {
            const std::string given = item.first.cast<std::string>();
            const BlockKey* known = nullptr;
            for (const BlockKey& k : keys)
                if (given == k.name) known = &k;
            if (!known) throw py::type_error(className + "() got an unexpected keyword argument '" + given + "' (known: " + keyNames(keys) + ")");
            if (block.keys.contains(known->key)) throw py::type_error(className + "() got two values for '" + given + "'");
            if (!item.second.is_none()) block.keys[known->key] = item.second;
        }
        return block;
    }));
    for (const BlockKey& k : keys) {
        const std::string key = k.key;
        cls.def_property(
            k.name, [key](const Block& b) { return b.keys.contains(key) ? py::object(b.keys[key.c_str()]) : py::object(py::none()); },
            [key](Block& b, const py::object& value) {
                b.keys = copied(b.keys);  // its own dict: a copy of the block keeps what it had
                if (value.is_none()) {
                    if (b.keys.contains(key)) PyDict_DelItemString(b.keys.ptr(), key.c_str());
                } else {
                    b.keys[key.c_str()] = value;
                }
            },
            k.doc);
    }
    cls.def("__repr__", [keys, className](const Block& b) {
        std::string text = "celray." + className + "(";
        bool first = true;
        for (const BlockKey& k : keys) {
            if (!b.keys.contains(k.key)) continue;
            text += std::string(first ? "" : ", ") + k.name + "=" + py::repr(py::object(b.keys[k.key])).cast<std::string>();
            first = false;
        }
        return text + ")";
    });
}

py::tuple colorTuple(const glm::vec3& c) { return fromVec3(c); }

Band bandOf(const ToonModelBand& band) {
    Band b;
    b.keys["above"] = band.above;
    if (band.hasColor) b.keys["color"] = colorTuple(band.color);
    else b.keys["level"] = band.level;
    return b;
}

py::object highlightOf(const ToonHighlight& h) {
    if (!h.enabled) return py::none();
    Highlight out;
    out.keys["threshold"] = h.threshold;
    out.keys["softness"] = h.softness;
    if (h.hasColor) out.keys["color"] = colorTuple(h.color);
    else out.keys["multiplier"] = h.multiplier;
    out.keys["allowDarker"] = h.allowDarker;
    return py::cast(out);
}

py::object rimOf(const ToonRim& r) {
    if (!r.enabled) return py::none();
    Rim out;
    out.keys["threshold"] = r.threshold;
    out.keys["width"] = r.width;
    out.keys["color"] = colorTuple(r.color);
    out.keys["litSideOnly"] = r.litSideOnly;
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

Band(above, color=None, level=None): give exactly one of color and level. Bands go from dark to
bright, the first above 0.)",
                    {{"above", "above", "The intensity in [0, 1] above which the band starts (the first band's is 0)."},
                     {"color", "color", "A flat colour (3 numbers, 0 or more), or None."},
                     {"level", "level", "The seed's formula at one intensity: ambient + diffuse * level (0 or more), or None."}});
    bindBlock<Highlight>(m, "Highlight", R"(The general model's highlight (the toon block's "highlight"): where the intensity is above
`threshold` (blended over `softness`) the colour becomes `color`, or the band colour times
`multiplier`; never darker than the band under it unless `allow_darker`.

Highlight(threshold=None, softness=None, color=None, multiplier=None, allow_darker=None, enabled=None)
None leaves a key to what it was (the preset's) or its default: threshold 0.95, softness 0,
multiplier 1.5, allow_darker False. Give color or multiplier, not both.)",
                         {{"threshold", "threshold", "Intensity in [0, 1] above which the highlight shows: its size."},
                          {"softness", "softness", "Blend width in intensity around the threshold, in [0, 1]: its edge's shape."},
                          {"color", "color", "A colour of its own (3 numbers, 0 or more)."},
                          {"multiplier", "multiplier", "The band colour times this (0 or more), instead of a colour."},
                          {"allow_darker", "allowDarker", "True lets the highlight be darker than the band under it."},
                          {"enabled", "enabled", "False: no highlight (what Toon(highlight=None) reads back as)."}});
    bindBlock<Rim>(m, "Rim", R"(The general model's rim light (the toon block's "rim"): where N.V is at or under `threshold`
(blended over `width`) the colour becomes `color`; with lit_side_only only where the light reaches.

Rim(threshold=None, width=None, color=None, lit_side_only=None, enabled=None)
None leaves a key to what it was (the preset's) or its default: threshold 0.3, width 0,
color (1, 1, 1), lit_side_only True.)",
                   {{"threshold", "threshold", "N.V in [0, 1] at or under which the rim shows."},
                    {"width", "width", "Blend width in N.V around the threshold, in [0, 1]."},
                    {"color", "color", "The rim's colour (3 numbers, 0 or more)."},
                    {"lit_side_only", "litSideOnly", "True: only where the intensity after the shadow test is above 0."},
                    {"enabled", "enabled", "False: no rim."}});
}

}  // namespace

void bindToon(py::module_& m) {
    bindBlocks(m);
    py::class_<ToonPreset> toon(m, "Toon", R"(The toon look: the scene file's "toon" block, a preset and the keys that override it.

Toon(preset="seed", lighting=None, silhouette_threshold=None, band_threshold=None,
     highlight_threshold=None, mid_scale=None, low_scale=None, silhouette_line=None,
     bands=None, ramp=None, softness=None, shadow_color=None, shadow_tint=None,
     highlight=None, rim=None)
Each keyword is the block's key in snake_case, read by the scene file's own reader: None keeps the
preset's value, anything else means what the key means in a file (scenes/README.md, "toon" and
"The general toon model"), and a bad value raises celray.SettingError with the file's message.
bands (a list of celray.Band), ramp (an image file), softness, shadow_color or shadow_tint,
highlight (celray.Highlight) and rim (celray.Rim) are the general toon model: any of them turns it
on, over the preset's (cel and soft have one). Presets: celray.presets().)");
    toon.def(py::init([](const std::string& preset, const py::object& lighting, const py::object& silhouette, const py::object& band,
                         const py::object& highlightThreshold, const py::object& mid, const py::object& low, const py::object& line,
                         const py::object& bands, const py::object& ramp, const py::object& softness, const py::object& shadowColor,
                         const py::object& shadowTint, const py::object& highlight, const py::object& rim) {
                 ToonPreset t;
                 readToonKeys(t, givenKeys({{"preset", py::str(preset)},
                                            {"lighting", lighting},
                                            {"silhouetteThreshold", silhouette},
                                            {"bandThreshold", band},
                                            {"highlightThreshold", highlightThreshold},
                                            {"midScale", mid},
                                            {"lowScale", low},
                                            {"silhouetteLine", line},
                                            {"bands", bands},
                                            {"ramp", ramp},
                                            {"softness", softness},
                                            {"shadowColor", shadowColor},
                                            {"shadowTint", shadowTint},
                                            {"highlight", highlight},
                                            {"rim", rim}}));
                 return t;
             }),
             py::arg("preset") = "seed", py::arg("lighting") = py::none(), py::arg("silhouette_threshold") = py::none(),
             py::arg("band_threshold") = py::none(), py::arg("highlight_threshold") = py::none(), py::arg("mid_scale") = py::none(),
             py::arg("low_scale") = py::none(), py::arg("silhouette_line") = py::none(), py::arg("bands") = py::none(),
             py::arg("ramp") = py::none(), py::arg("softness") = py::none(), py::arg("shadow_color") = py::none(),
             py::arg("shadow_tint") = py::none(), py::arg("highlight") = py::none(), py::arg("rim") = py::none());
    toon.def_readonly("preset", &ToonPreset::name, "The preset the numbers started from.");
    toon.def_property(
        "lighting", [](const ToonPreset& t) { return std::string(lightingModeName(t.lighting)); },
        [](ToonPreset& t, const py::object& name) { setToonKey(t, "lighting", name); },
        "\"seed\" (the seed's light direction quirk) or \"point\" (L = normalize(light - P)).");
    toon.def_readwrite("silhouette_threshold", &ToonPreset::silhouetteThreshold, "N.V at or under this is the black line.");
    toon.def_readwrite("band_threshold", &ToonPreset::bandThreshold, "Intensity above this (and under the highlight) is the mid band.");
    toon.def_readwrite("highlight_threshold", &ToonPreset::highlightThreshold, "Intensity above this multiplies by shininess.");
    toon.def_readwrite("mid_scale", &ToonPreset::midScale, "The mid band's factor.");
    toon.def_readwrite("low_scale", &ToonPreset::lowScale, "The low band's factor.");
    toon.def_readwrite("silhouette_line", &ToonPreset::silhouetteLine, "False: no pixel goes black for facing away.");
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
