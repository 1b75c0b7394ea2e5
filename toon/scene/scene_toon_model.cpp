#include "toon/scene/scene_toon_model.hpp"

#include <filesystem>

#include "toon/scene/field_reader.hpp"

namespace celray {

namespace {

// Shape and type only: the model's rules (ranges, order, overlaps) are validateToonModel's, which
// readToonModel calls once the block is read.
ToonModelBand readBand(const ObjectReader& r) {
    ToonModelBand band;
    if (!r.has("above")) r.fail(r.join("above"), "missing: each band says above which intensity it starts");
    if (r.has("color") == r.has("level")) r.fail(r.join("color"), "give exactly one of \"color\" and \"level\"");
    readFields(r, kBandFields, band);
    if (r.has("color")) {
        band.hasColor = true;
        r.vec3("color", band.color);
    }
    r.rejectUnknownKeys(fieldKeys(kBandFields));
    return band;
}

void readBands(const ObjectReader& r, ToonModel& model) {
    const json& list = r.at("bands");
    if (!list.is_array() || list.empty() || list.size() > std::size_t(kMaxToonBands))
        r.fail(r.join("bands"), "expected an array of 1 to " + std::to_string(kMaxToonBands) + " bands, got " + ObjectReader::describe(list));
    model.bands.clear();
    for (std::size_t k = 0; k < list.size(); ++k)
        model.bands.push_back(readBand(ObjectReader(list[k], r.join("bands") + "[" + std::to_string(k) + "]", r.source())));
    model.ramp.clear();
    model.rampPath.clear();
}

void readHighlight(const ObjectReader& r, ToonHighlight& h) {
    if (r.has("color") && r.has("multiplier")) r.fail(r.join("multiplier"), "give either \"color\" or \"multiplier\", not both");
    h.enabled = true;
    readFields(r, kHighlightFields, h);
    if (r.has("color")) {
        h.hasColor = true;
        r.vec3("color", h.color);
    }
    if (r.has("multiplier")) h.hasColor = false;
    r.rejectUnknownKeys(fieldKeys(kHighlightFields));
}

void readRim(const ObjectReader& r, ToonRim& rim) {
    rim.enabled = true;
    readFields(r, kRimFields, rim);
    r.rejectUnknownKeys(fieldKeys(kRimFields));
}

void readAmbientOcclusion(const ObjectReader& r, ToonAmbientOcclusion& ao) {
    ao.enabled = true;
    readFields(r, kAmbientOcclusionFields, ao);
    r.rejectUnknownKeys(fieldKeys(kAmbientOcclusionFields));
}

}  // namespace

const std::vector<std::string>& toonModelKeys() {
    static const std::vector<std::string> keys = fieldKeys(kToonModelFields);
    return keys;
}

void readToonModel(const ObjectReader& r, ToonPreset& toon) {
    bool any = false;
    for (const std::string& key : toonModelKeys()) any = any || r.has(key.c_str());
    if (!any) return;
    ToonModel& model = toon.model ? *toon.model : toon.model.emplace();
    if (r.has("bands") && r.has("ramp")) r.fail(r.join("ramp"), "give either \"bands\" or \"ramp\", not both");
    if (r.has("bands")) readBands(r, model);
    if (r.has("ramp")) {
        std::string file;
        r.string("ramp", file);
        if (file.empty()) r.fail(r.join("ramp"), "expected the name of an image file, got an empty string");
        const std::filesystem::path path(file);
        model.rampPath = path.is_absolute() ? file : (std::filesystem::path(r.source()).parent_path() / path).lexically_normal().string();
        model.ramp.clear();
        model.bands.clear();
    }
    readFields(r, kToonModelFields, model);
    if (r.has("shadowColor") && r.has("shadowTint")) r.fail(r.join("shadowTint"), "give either \"shadowColor\" or \"shadowTint\", not both");
    if (r.has("shadowColor")) {
        model.shadowMode = ShadowColorMode::Color;
        r.vec3("shadowColor", model.shadowColor);
    }
    if (r.has("shadowTint")) {
        model.shadowMode = ShadowColorMode::Tint;
        r.vec3("shadowTint", model.shadowColor);
    }
    if (r.has("highlight")) readHighlight(ObjectReader(r.at("highlight"), r.join("highlight"), r.source()), model.highlight);
    if (r.has("rim")) readRim(ObjectReader(r.at("rim"), r.join("rim"), r.source()), model.rim);
    if (r.has("ao")) readAmbientOcclusion(ObjectReader(r.at("ao"), r.join("ao"), r.source()), model.ao);
    validateToonModel(model, r.source(), r.path());
}

}  // namespace celray
