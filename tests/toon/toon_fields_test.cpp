// The field tables (celray/parameter_table.hpp): each table against its struct's members. Every
// member a table declares is set through the table and compared with a struct set by hand, member
// by member (a table entry aimed at the wrong member, or a member missing, fails); the layout check
// sees a struct member that no table and no listed exception covers; the scene reader is driven by
// the tables.
#include <algorithm>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/parameters.hpp>
#include <celray/scene_file.hpp>
#include "toon/shading/material_fields.hpp"

using namespace celray;

namespace {

// A value no default has: field i of a table, component c (exact in float and in JSON).
float distinctValue(std::size_t i, int component) { return float(int(i) * 10 + component + 1) / 64.0f; }
glm::vec3 distinctVector(std::size_t i) { return {distinctValue(i, 0), distinctValue(i, 1), distinctValue(i, 2)}; }

// Sets every member the table declares to its distinct value, through the table's pointers.
template <class T, std::size_t N>
T setThroughTable(const std::array<Field<T>, N>& table, T object = T{}) {
    for (std::size_t i = 0; i < N; ++i) {
        const Field<T>& f = table[i];
        if (f.number) object.*f.number = distinctValue(i, 0);
        if (f.integer) object.*f.integer = int(i) + 2;
        if (f.flag) object.*f.flag = !(object.*f.flag);
        if (f.vector) object.*f.vector = distinctVector(i);
        if (f.setChoice) f.setChoice(object, (f.getChoice(object) + 1) % f.choiceCount);
    }
    return object;
}

// The same values set by hand, by member name: index i is the member's place in its table.
ToonRim rimByHand() {
    ToonRim r;
    r.enabled = !r.enabled;
    r.threshold = distinctValue(1, 0);
    r.width = distinctValue(2, 0);
    r.color = distinctVector(3);
    r.litSideOnly = !r.litSideOnly;
    r.power = distinctValue(5, 0);
    return r;
}
bool sameRim(const ToonRim& a, const ToonRim& b) {
    return a.enabled == b.enabled && a.threshold == b.threshold && a.width == b.width && a.color == b.color &&
           a.litSideOnly == b.litSideOnly && a.power == b.power;
}

ToonHighlight highlightByHand() {
    ToonHighlight h;
    h.enabled = !h.enabled;
    h.threshold = distinctValue(1, 0);
    h.softness = distinctValue(2, 0);
    h.color = distinctVector(3);
    h.multiplier = distinctValue(4, 0);
    h.allowDarker = !h.allowDarker;
    h.hasColor = !h.hasColor;
    return h;
}
bool sameHighlight(const ToonHighlight& a, const ToonHighlight& b) {
    return a.enabled == b.enabled && a.threshold == b.threshold && a.softness == b.softness && a.hasColor == b.hasColor &&
           a.color == b.color && a.multiplier == b.multiplier && a.allowDarker == b.allowDarker;
}

ToonPreset presetByHand() {
    ToonPreset p;
    p.lighting = LightingMode::Point;
    p.silhouetteThreshold = distinctValue(2, 0);
    p.bandThreshold = distinctValue(3, 0);
    p.highlightThreshold = distinctValue(4, 0);
    p.midScale = distinctValue(5, 0);
    p.lowScale = distinctValue(6, 0);
    p.silhouetteLine = !p.silhouetteLine;
    p.grazingFlat = !p.grazingFlat;
    return p;
}
bool samePresetFields(const ToonPreset& a, const ToonPreset& b) {
    return a.lighting == b.lighting && a.silhouetteThreshold == b.silhouetteThreshold && a.bandThreshold == b.bandThreshold &&
           a.highlightThreshold == b.highlightThreshold && a.midScale == b.midScale && a.lowScale == b.lowScale &&
           a.silhouetteLine == b.silhouetteLine && a.grazingFlat == b.grazingFlat;
}

LineStyle linesByHand() {
    LineStyle s;
    s.enabled = !s.enabled;
    s.width = distinctValue(1, 0);
    s.color = distinctVector(2);
    s.creaseAngle = distinctValue(4, 0);
    s.depthThreshold = distinctValue(5, 0);
    s.quality = 6 + 2;
    s.farWidth = distinctValue(7, 0);
    s.nearDistance = distinctValue(8, 0);
    s.farDistance = distinctValue(9, 0);
    s.taper = distinctValue(10, 0);
    s.creaseOnSmooth = !s.creaseOnSmooth;
    s.minLength = distinctValue(12, 0);
    s.inReflections = !s.inReflections;
    s.priority = 14 + 2;
    return s;
}
bool sameLines(const LineStyle& a, const LineStyle& b) {
    return a.enabled == b.enabled && a.width == b.width && a.color == b.color && a.kinds == b.kinds && a.creaseAngle == b.creaseAngle &&
           a.depthThreshold == b.depthThreshold && a.quality == b.quality && a.farWidth == b.farWidth && a.nearDistance == b.nearDistance &&
           a.farDistance == b.farDistance && a.taper == b.taper && a.creaseOnSmooth == b.creaseOnSmooth && a.minLength == b.minLength &&
           a.inReflections == b.inReflections && a.priority == b.priority;
}

// Where a member lies in its struct, as a byte range: the table's members and the members left
// out on purpose.
struct MemberSpan {
    std::string name;
    std::size_t offset, size, align;
};

template <class T, class M>
MemberSpan spanOf(const char* name, M T::*member) {
    static const T object{};
    const auto* base = reinterpret_cast<const unsigned char*>(&object);
    const auto* at = reinterpret_cast<const unsigned char*>(&(object.*member));
    return {name, std::size_t(at - base), sizeof(M), alignof(M)};
}

template <class T, std::size_t N>
std::vector<MemberSpan> tableSpans(const std::array<Field<T>, N>& table) {
    std::vector<MemberSpan> spans;
    for (const Field<T>& f : table) {
        if (f.number) spans.push_back(spanOf(f.key, f.number));
        if (f.integer) spans.push_back(spanOf(f.key, f.integer));
        if (f.flag) spans.push_back(spanOf(f.key, f.flag));
        if (f.vector) spans.push_back(spanOf(f.key, f.vector));
    }
    // Two keys on one member (shadowColor, shadowTint) count once.
    std::sort(spans.begin(), spans.end(), [](const MemberSpan& a, const MemberSpan& b) { return a.offset < b.offset; });
    spans.erase(std::unique(spans.begin(), spans.end(), [](const MemberSpan& a, const MemberSpan& b) { return a.offset == b.offset; }),
                spans.end());
    return spans;
}

// Empty when the spans tile T exactly (only alignment padding between them); otherwise where not.
std::string layoutGaps(std::vector<MemberSpan> spans, std::size_t size, std::size_t align) {
    std::sort(spans.begin(), spans.end(), [](const MemberSpan& a, const MemberSpan& b) { return a.offset < b.offset; });
    std::ostringstream out;
    const auto padded = [](std::size_t at, std::size_t to) { return (at + to - 1) / to * to; };
    std::size_t end = 0;
    std::string previous = "the start";
    for (const MemberSpan& s : spans) {
        if (s.offset != padded(end, s.align)) out << "bytes " << end << ".." << s.offset << " between " << previous << " and " << s.name << "; ";
        end = s.offset + s.size;
        previous = s.name;
    }
    if (padded(end, align) != size) out << "bytes " << end << ".." << size << " after " << previous << "; ";
    return out.str();
}

}  // namespace

TEST(ToonFields, SettingEveryDeclaredMemberThroughTheTableMatchesTheStructSetByHand) {
    EXPECT_TRUE(sameRim(setThroughTable(kRimFields), rimByHand()));
    EXPECT_TRUE(sameHighlight(setThroughTable(kHighlightFields), highlightByHand()));
    EXPECT_TRUE(samePresetFields(setThroughTable(kToonPresetFields), presetByHand()));
    EXPECT_TRUE(sameLines(setThroughTable(kLineFields), linesByHand()));
    const ToonModel model = setThroughTable(kToonModelFields);
    EXPECT_EQ(model.softness, distinctValue(2, 0));
    EXPECT_EQ(model.shadowColor, distinctVector(4));  // shadowTint, after shadowColor, on the same member
    EXPECT_EQ(model.shadowMode, ShadowColorMode::Color);
    const Material m = setThroughTable(kMaterialFields);
    EXPECT_EQ(m.ambientColor, distinctVector(0));
    EXPECT_EQ(m.diffuseColor, distinctVector(1));
    EXPECT_EQ(m.specularColor, distinctVector(2));
    EXPECT_EQ(m.emissionColor, distinctVector(3));
    EXPECT_EQ(m.opacity, distinctValue(4, 0));
    EXPECT_EQ(m.shininess, distinctValue(5, 0));
}

TEST(ToonFields, TheComparisonByHandSeesAWrongMember) {
    // The check above fails for a table entry aimed at another member of the same type.
    constexpr std::array<Field<ToonRim>, 6> swapped = {
        kRimFields[0], fields::number("threshold", &ToonRim::width, between(0, 1), ""), kRimFields[2], kRimFields[3], kRimFields[4], kRimFields[5]};
    EXPECT_FALSE(sameRim(setThroughTable(swapped), rimByHand()));
}

TEST(ToonFields, TablesCoverEveryMember) {
    // A new member of these structs must be in its table (or listed here when it is not a
    // parameter): the tables are how the scene file, validation, the GLSL uniforms, Python and
    // Blender learn of it.
    std::vector<MemberSpan> rim = tableSpans(kRimFields);
    EXPECT_EQ(layoutGaps(rim, sizeof(ToonRim), alignof(ToonRim)), "");
    EXPECT_EQ(layoutGaps(tableSpans(kHighlightFields), sizeof(ToonHighlight), alignof(ToonHighlight)), "");
    EXPECT_EQ(layoutGaps(tableSpans(kBandFields), sizeof(ToonModelBand), alignof(ToonModelBand)), "");
    EXPECT_EQ(layoutGaps(tableSpans(kAmbientOcclusionFields), sizeof(ToonAmbientOcclusion), alignof(ToonAmbientOcclusion)), "");
    std::vector<MemberSpan> model = tableSpans(kToonModelFields);
    model.push_back(spanOf("bands", &ToonModel::bands));
    model.push_back(spanOf("rampPath", &ToonModel::rampPath));
    model.push_back(spanOf("ramp", &ToonModel::ramp));
    model.push_back(spanOf("shadowMode", &ToonModel::shadowMode));
    model.push_back(spanOf("highlight", &ToonModel::highlight));
    model.push_back(spanOf("rim", &ToonModel::rim));
    model.push_back(spanOf("ao", &ToonModel::ao));
    EXPECT_EQ(layoutGaps(model, sizeof(ToonModel), alignof(ToonModel)), "");
    std::vector<MemberSpan> toon = tableSpans(kToonPresetFields);
    toon.push_back(spanOf("name", &ToonPreset::name));
    toon.push_back(spanOf("lighting", &ToonPreset::lighting));
    toon.push_back(spanOf("model", &ToonPreset::model));
    toon.push_back(spanOf("featureLines", &ToonPreset::featureLines));
    EXPECT_EQ(layoutGaps(toon, sizeof(ToonPreset), alignof(ToonPreset)), "");
    std::vector<MemberSpan> lines = tableSpans(kLineFields);
    lines.push_back(spanOf("kinds", &LineStyle::kinds));
    EXPECT_EQ(layoutGaps(lines, sizeof(LineStyle), alignof(LineStyle)), "");
    std::vector<MemberSpan> light = tableSpans(kLightFields);
    light.push_back(spanOf("type", &Light::type));
    light.push_back(spanOf("shadows", &Light::shadows));
    EXPECT_EQ(layoutGaps(light, sizeof(Light), alignof(Light)), "");
    std::vector<MemberSpan> material = tableSpans(kMaterialFields);
    material.push_back(spanOf("diffuseTexture", &Material::diffuseTexture));
    material.push_back(spanOf("lines", &Material::lines));  // the material's own styles (its "lines" and "toon" blocks)
    material.push_back(spanOf("toon", &Material::toon));
    for (const MemberSpan& span : tableSpans(kTracedMaterialFields)) material.push_back(span);
    material.push_back(spanOf("glass", &Material::glass));
    std::vector<MemberSpan> glass = tableSpans(kGlassFields);
    glass.push_back(spanOf("enabled", &Glass::enabled));
    EXPECT_EQ(layoutGaps(glass, sizeof(Glass), alignof(Glass)), "");
    EXPECT_EQ(layoutGaps(material, sizeof(Material), alignof(Material)), "");
}

// The layout check itself fails for a struct with a member its table misses, wherever it sits.
struct WithExtra {
    float listed = 0.0f;
    glm::vec3 missed{0.0f};
    float alsoListed = 0.0f;
};

TEST(ToonFields, TheLayoutCheckSeesAMissingMember) {
    constexpr std::array<Field<WithExtra>, 2> table = {fields::number("listed", &WithExtra::listed, anyFinite(), ""),
                                                       fields::number("alsoListed", &WithExtra::alsoListed, anyFinite(), "")};
    EXPECT_EQ(layoutGaps(tableSpans(table), sizeof(WithExtra), alignof(WithExtra)), "bytes 4..16 between listed and alsoListed; ");
    std::vector<MemberSpan> all = tableSpans(table);
    all.push_back(spanOf("missed", &WithExtra::missed));
    EXPECT_EQ(layoutGaps(all, sizeof(WithExtra), alignof(WithExtra)), "");
}

TEST(ToonFields, SceneFileReadsEveryKeyThroughTheTable) {
    // Every generically read key of the preset and the rim, with the values set by hand above.
    const std::string json = R"({"toon": {"preset": "cel", "lighting": "point", "silhouetteThreshold": 0.328125,
        "bandThreshold": 0.484375, "highlightThreshold": 0.640625, "midScale": 0.796875, "lowScale": 0.953125,
        "silhouetteLine": false, "rim": {"enabled": true, "threshold": 0.171875, "width": 0.328125,
        "color": [0.484375, 0.5, 0.515625], "litSideOnly": false, "power": 0.796875}}, "objects": [{"mesh": "m.obj"}]})";
    const SceneDescription d = parseSceneDescription(json, "scene.json");
    EXPECT_TRUE(samePresetFields(d.scene.toon, presetByHand()));
    ToonRim rim = rimByHand();
    rim.enabled = true;
    EXPECT_TRUE(sameRim(d.scene.toon.model->rim, rim));
}

TEST(ToonFields, UnknownKeyListsTheTableKeys) {
    try {
        parseSceneDescription(R"({"toon": {"midscale": 1}, "objects": [{"mesh": "m.obj"}]})", "scene.json");
        FAIL() << "midscale was accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "scene.json: toon.midscale: unknown key (known keys here: preset, lighting, silhouetteThreshold, "
                     "bandThreshold, highlightThreshold, midScale, lowScale, silhouetteLine, grazingFlat, "
                     "bands, ramp, softness, shadowColor, shadowTint, highlight, rim, ao)");
    }
    try {
        parseSceneDescription(R"({"toon": {"preset": "cel", "rim": {"powr": 2}}, "objects": [{"mesh": "m.obj"}]})", "scene.json");
        FAIL() << "powr was accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "scene.json: toon.rim.powr: unknown key (known keys here: enabled, threshold, width, color, litSideOnly, power)");
    }
}

TEST(ToonFields, FieldsEqualComparesEveryField) {
    const ToonPreset seed{};
    EXPECT_TRUE(fieldsEqual(kToonPresetFields, seed, presetByName("seed")));
    for (std::size_t i = 0; i < kToonPresetFields.size(); ++i) {
        if (kToonPresetFields[i].role == FieldRole::Custom) continue;  // preset: no member
        std::array<Field<ToonPreset>, 1> one = {kToonPresetFields[i]};
        const ToonPreset changed = setThroughTable(one, seed);
        EXPECT_FALSE(fieldsEqual(kToonPresetFields, seed, changed)) << kToonPresetFields[i].key;
    }
    Material a, b;
    EXPECT_TRUE(fieldsEqual(kMaterialFields, a, b));
    b.emissionColor.z = 0.5f;
    EXPECT_FALSE(fieldsEqual(kMaterialFields, a, b));
}

TEST(ToonFields, ThePublicViewListsEveryKeyWithItsDefaultAndRange) {
    const Parameter* power = findParameter("toon.rim.power");
    ASSERT_NE(power, nullptr);
    EXPECT_EQ(power->type, FieldType::Float);
    EXPECT_EQ(std::get<double>(power->defaultValue), 1.0);
    EXPECT_TRUE(power->range.minOpen);
    EXPECT_EQ(power->range.max, 16.0);
    EXPECT_EQ(power->uniform, "model.rim.power");
    const Parameter* lighting = findParameter("toon.lighting");
    ASSERT_NE(lighting, nullptr);
    EXPECT_EQ(lighting->choices, (std::vector<std::string>{"seed", "point"}));
    EXPECT_EQ(std::get<std::string>(lighting->defaultValue), "seed");
    const Parameter* preset = findParameter("toon.preset");
    ASSERT_NE(preset, nullptr);
    EXPECT_EQ(preset->choices.size(), builtinPresets().size());
    EXPECT_EQ(std::get<double>(findParameter("lines.width")->defaultValue), 2.0);
    EXPECT_EQ(std::get<double>(findParameter("image.samples")->defaultValue), 1.0);
    EXPECT_EQ(findParameter("toon.rim.hasColor"), nullptr);  // derived state is no key
    std::set<std::string> keys;
    for (const Parameter& p : parameters()) EXPECT_TRUE(keys.insert(p.key).second) << p.key;
}
