#pragma once
// The numeric fields of the toon model, declared once. Each field's name is at the same time its
// scene-file key (toon.<name>, objects[i].material.<name>), its GLSL uniform (phong.frag,
// toon.frag) and its key in report.json, so a field added here reaches the scene reader, the
// raster uniforms, the report and the seed test together; a field left out of a table reaches none
// of them (tests/toon/toon_fields_test.cpp counts the fields to catch that).
//
// Non-numeric fields stay with their consumers: ToonPreset::name (scene key "preset") and
// ToonPreset::lighting (key "lighting", the int uniform pointLighting) each need their own parsing.
#include <array>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

#include <celray/material.hpp>
#include <celray/toon_preset.hpp>

namespace celray {

enum class FieldKind { Float, Vec3 };

// One numeric member of T; exactly one of the two member pointers is set, the one `kind` names.
template <class T>
struct Field {
    const char* name;
    FieldKind kind;
    float T::*number;
    glm::vec3 T::*vector;
};

template <class T>
constexpr Field<T> floatField(const char* name, float T::*member) { return {name, FieldKind::Float, member, nullptr}; }
template <class T>
constexpr Field<T> vec3Field(const char* name, glm::vec3 T::*member) { return {name, FieldKind::Vec3, nullptr, member}; }

// In the order the scene file documents them and report.json has always listed them.
inline constexpr std::array<Field<ToonPreset>, 5> kToonFields = {
    floatField("silhouetteThreshold", &ToonPreset::silhouetteThreshold),
    floatField("bandThreshold", &ToonPreset::bandThreshold),
    floatField("highlightThreshold", &ToonPreset::highlightThreshold),
    floatField("midScale", &ToonPreset::midScale),
    floatField("lowScale", &ToonPreset::lowScale),
};

inline constexpr std::array<Field<Material>, 6> kMaterialFields = {
    vec3Field("ambientColor", &Material::ambientColor),
    vec3Field("diffuseColor", &Material::diffuseColor),
    vec3Field("specularColor", &Material::specularColor),
    vec3Field("emissionColor", &Material::emissionColor),
    floatField("opacity", &Material::opacity),
    floatField("shininess", &Material::shininess),
};

// Calls visit(name, member) for every field of the table, member being float& or glm::vec3&
// (const when object is), so one generic lambda serves both kinds.
template <class T, std::size_t N, class Object, class Visit>
void forEachField(const std::array<Field<T>, N>& table, Object& object, Visit&& visit) {
    static_assert(std::is_same_v<std::remove_const_t<Object>, T>, "the table belongs to another struct");
    for (const Field<T>& f : table) {
        if (f.kind == FieldKind::Float)
            visit(f.name, object.*f.number);
        else
            visit(f.name, object.*f.vector);
    }
}

// The table's names, in its order (the known-key lists of the scene reader start with these).
template <class T, std::size_t N>
std::vector<std::string> fieldNames(const std::array<Field<T>, N>& table) {
    std::vector<std::string> names;
    for (const Field<T>& f : table) names.emplace_back(f.name);
    return names;
}

// Exact (==) equality of every field of the table, nothing else.
template <class T, std::size_t N>
bool fieldsEqual(const std::array<Field<T>, N>& table, const T& a, const T& b) {
    for (const Field<T>& f : table) {
        if (f.kind == FieldKind::Float ? a.*f.number != b.*f.number : a.*f.vector != b.*f.vector) return false;
    }
    return true;
}

}  // namespace celray
