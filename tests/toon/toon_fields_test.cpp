// The field tables of toon/shading/toon_fields.hpp: complete, unambiguous, and the scene reader
// really driven by them (the raster uniforms, report.json and isSeedShading use the same tables).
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

TEST(ToonFields, TablesCoverEveryNumericMember) {
    // A new float or vec3 member of ToonPreset or Material must be added to its table (and then
    // here): the tables are how the scene file, the GL uniforms and the report learn of it.
    EXPECT_EQ(kToonFields.size(), 5u);
    EXPECT_EQ(kMaterialFields.size(), 6u);
    expectWellFormed(kToonFields);
    expectWellFormed(kMaterialFields);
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
