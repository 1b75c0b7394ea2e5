// The field tables of toon/shading/toon_fields.hpp: complete, unambiguous, and the scene reader
// really driven by them (the raster uniforms, report.json and isSeedShading use the same tables).
#include <algorithm>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include "toon/shading/toon_fields.hpp"

using namespace celray;

namespace {

// A value no default has and no other field of the scene gets: field i of a table, component c.
float distinctValue(int table, std::size_t i, int component) {
    return float(table * 100 + int(i) * 10 + component + 1) / 64.0f;  // exact in float and JSON
}

template <class T, std::size_t N>
std::string fieldsJson(const std::array<Field<T>, N>& table, int tableId) {
    std::ostringstream out;
    out.precision(17);  // the default six digits would round 1.578125
    for (std::size_t i = 0; i < N; ++i) {
        out << (i ? ", " : "") << '"' << table[i].name << "\": ";
        if (table[i].kind == FieldKind::Float)
            out << distinctValue(tableId, i, 0);
        else
            out << '[' << distinctValue(tableId, i, 0) << ", " << distinctValue(tableId, i, 1) << ", " << distinctValue(tableId, i, 2) << ']';
    }
    return out.str();
}

template <class T, std::size_t N>
void expectDistinctValues(const std::array<Field<T>, N>& table, const T& object, int tableId) {
    for (std::size_t i = 0; i < N; ++i) {
        SCOPED_TRACE(table[i].name);
        if (table[i].kind == FieldKind::Float) {
            EXPECT_EQ(object.*table[i].number, distinctValue(tableId, i, 0));
        } else {
            EXPECT_EQ(object.*table[i].vector,
                      glm::vec3(distinctValue(tableId, i, 0), distinctValue(tableId, i, 1), distinctValue(tableId, i, 2)));
        }
    }
}

template <class T, std::size_t N>
void expectWellFormed(const std::array<Field<T>, N>& table) {
    for (const Field<T>& f : table) {
        SCOPED_TRACE(f.name);
        // Exactly the pointer the kind names, so forEachField never dereferences a null one.
        EXPECT_EQ(f.number != nullptr, f.kind == FieldKind::Float);
        EXPECT_EQ(f.vector != nullptr, f.kind == FieldKind::Vec3);
    }
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = i + 1; j < N; ++j) {
            const bool same = table[i].kind == table[j].kind &&
                              (table[i].kind == FieldKind::Float ? table[i].number == table[j].number : table[i].vector == table[j].vector);
            EXPECT_FALSE(same) << table[i].name << " and " << table[j].name << " are the same member";
        }
}

// Where a member lies in its struct: the table's members and the members the tables leave out on
// purpose (named in toon_fields.hpp), as byte ranges.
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
    for (const Field<T>& f : table)
        spans.push_back(f.kind == FieldKind::Float ? spanOf(f.name, f.number) : spanOf(f.name, f.vector));
    return spans;
}

// Empty when the spans tile T exactly: each member's offset appears once, and between one member's
// end and the next member's offset there is only the padding the next one's alignment asks for
// (and after the last, only the padding to sizeof(T)). A member in neither list leaves a hole
// bigger than padding, or sizeof(T) bigger than the sum; the message names where.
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

TEST(ToonFields, TablesCoverEveryNumericMember) {
    // A new float or vec3 member of ToonPreset or Material must be added to its table (or, when it
    // needs parsing of its own, to the members left out below): the tables are how the scene file,
    // the GL uniforms and the report learn of it.
    std::vector<MemberSpan> toon = tableSpans(kToonFields);
    toon.push_back(spanOf("name", &ToonPreset::name));
    toon.push_back(spanOf("lighting", &ToonPreset::lighting));
    toon.push_back(spanOf("silhouetteLine", &ToonPreset::silhouetteLine));
    toon.push_back(spanOf("model", &ToonPreset::model));
    toon.push_back(spanOf("featureLines", &ToonPreset::featureLines));
    EXPECT_EQ(layoutGaps(toon, sizeof(ToonPreset), alignof(ToonPreset)), "");
    std::vector<MemberSpan> material = tableSpans(kMaterialFields);
    material.push_back(spanOf("diffuseTexture", &Material::diffuseTexture));
    EXPECT_EQ(layoutGaps(material, sizeof(Material), alignof(Material)), "");
    expectWellFormed(kToonFields);
    expectWellFormed(kMaterialFields);
}

// The layout check itself fails for a struct with a member its table misses, wherever it sits.
struct WithExtra {
    float listed = 0.0f;
    glm::vec3 missed{0.0f};
    float alsoListed = 0.0f;
};
struct WithExtraAtEnd {
    glm::vec3 listed{0.0f};
    float missed = 0.0f;
};

TEST(ToonFields, TheLayoutCheckSeesAMissingMember) {
    constexpr std::array<Field<WithExtra>, 2> table = {floatField("listed", &WithExtra::listed),
                                                       floatField("alsoListed", &WithExtra::alsoListed)};
    EXPECT_EQ(layoutGaps(tableSpans(table), sizeof(WithExtra), alignof(WithExtra)), "bytes 4..16 between listed and alsoListed; ");
    constexpr std::array<Field<WithExtraAtEnd>, 1> atEnd = {vec3Field("listed", &WithExtraAtEnd::listed)};
    EXPECT_EQ(layoutGaps(tableSpans(atEnd), sizeof(WithExtraAtEnd), alignof(WithExtraAtEnd)), "bytes 12..16 after listed; ");
    constexpr std::array<Field<WithExtraAtEnd>, 0> none = {};
    EXPECT_NE(layoutGaps(tableSpans(none), sizeof(WithExtraAtEnd), alignof(WithExtraAtEnd)), "");
    // And passes when the table is complete.
    std::vector<MemberSpan> all = tableSpans(table);
    all.push_back(spanOf("missed", &WithExtra::missed));
    EXPECT_EQ(layoutGaps(all, sizeof(WithExtra), alignof(WithExtra)), "");
}

TEST(ToonFields, NamesAreUniqueAcrossTablesAndTheOtherKeys) {
    // The toon and material uniforms share one GLSL namespace with the seed's other uniforms, and
    // each table shares its scene-file object with the keys read outside it.
    std::multiset<std::string> names = {"preset", "lighting", "pointLighting", "modelMatrix", "viewMatrix", "projectionMatrix",
                                        "lightPosition", "lightColor", "ambientStrength", "objectIndex"};
    for (const std::string& n : fieldNames(kToonFields)) names.insert(n);
    for (const std::string& n : fieldNames(kMaterialFields)) names.insert(n);
    for (const std::string& n : names) EXPECT_EQ(names.count(n), 1u) << n;
}

TEST(ToonFields, SceneFileReadsEveryFieldThroughTheTable) {
    const std::string json = R"({"toon": {"preset": "point", )" + fieldsJson(kToonFields, 1) +
                             R"(}, "objects": [{"mesh": "m.obj", "material": {)" + fieldsJson(kMaterialFields, 2) + "}}]}";
    const SceneDescription d = parseSceneDescription(json, "scene.json");
    expectDistinctValues(kToonFields, d.scene.toon, 1);
    expectDistinctValues(kMaterialFields, d.scene.objects.at(0).material, 2);
    EXPECT_EQ(d.scene.toon.lighting, LightingMode::Point);  // the preset's, not overwritten
    // The names point at the members they say (a table entry aimed at the wrong member would pass
    // the loop above but fail here).
    EXPECT_EQ(d.scene.toon.silhouetteThreshold, distinctValue(1, 0, 0));
    EXPECT_EQ(d.scene.toon.lowScale, distinctValue(1, 4, 0));
    EXPECT_EQ(d.scene.objects[0].material.ambientColor.x, distinctValue(2, 0, 0));
    EXPECT_EQ(d.scene.objects[0].material.shininess, distinctValue(2, 5, 0));
}

TEST(ToonFields, UnknownKeyListsTheTableNames) {
    try {
        parseSceneDescription(R"({"toon": {"midscale": 1}, "objects": [{"mesh": "m.obj"}]})", "scene.json");
        FAIL() << "midscale was accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "scene.json: toon.midscale: unknown key (known keys here: preset, lighting, silhouetteThreshold, "
                     "bandThreshold, highlightThreshold, midScale, lowScale, silhouetteLine, "
                     "bands, ramp, softness, shadowColor, shadowTint, highlight, rim)");
    }
}

TEST(ToonFields, FieldsEqualComparesEveryField) {
    const ToonPreset seed{};
    EXPECT_TRUE(fieldsEqual(kToonFields, seed, presetByName("seed")));
    for (const Field<ToonPreset>& f : kToonFields) {
        ToonPreset changed = seed;
        changed.*f.number += 0.01f;
        EXPECT_FALSE(fieldsEqual(kToonFields, seed, changed)) << f.name;
    }
    Material a, b;
    EXPECT_TRUE(fieldsEqual(kMaterialFields, a, b));
    b.emissionColor.z = 0.5f;
    EXPECT_FALSE(fieldsEqual(kMaterialFields, a, b));
}

}  // namespace
