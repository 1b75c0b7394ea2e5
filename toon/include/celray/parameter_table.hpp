#pragma once
// The look's parameters declared once: each settings struct's header holds, beside the struct, a
// table of its fields (scene-file key, type, range, one-line doc, whether it is a GLSL uniform, and
// the member it lives in). The scene reader reads the keys and lists the known ones from these
// tables, the validate functions check their ranges, the raster back end declares and fills the
// general model's uniform struct from them, and celray::parameters() (parameters.hpp) shows them
// to hosts, the Python module and the Blender add-on. A field's default is the struct's own
// initializer, read from a default-constructed struct: it is written once, in the struct.
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

enum class FieldType {
    Float,
    Int,
    Bool,
    Color,   // 3 numbers, each in the range
    Vec3,    // 3 numbers, each in the range
    Enum,    // a name among `choices`, held as the enum's value (its index in `choices`)
    String,  // the remaining types are read by their block's own reader (no member here)
    List,
    Block,
};

// How the field reaches the surfaces.
enum class FieldRole {
    Key,      // a scene-file key read generically; a GLSL uniform when `uniform` is set
    Custom,   // a scene-file key its block's reader reads by hand (a choice between keys, a list)
    Derived,  // not a key: state other keys set (a mode, a has-colour flag), a uniform only
};

// A closed or open interval; a range with infinite ends still requires a finite value.
struct FieldRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minOpen = false, maxOpen = false;
};
constexpr FieldRange anyFinite() { return {}; }
constexpr FieldRange between(double lo, double hi) { return {lo, hi, false, false}; }
constexpr FieldRange fromBelow(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
constexpr FieldRange atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
constexpr FieldRange above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }

// One field of T; the member pointer the type names is set (none for String, List, Block).
template <class T>
struct Field {
    const char* key;
    FieldType type;
    FieldRole role;
    FieldRange range;
    const char* doc;
    const char* unit = "";  // appended to the range in messages ("pixels")
    bool uniform = false;    // a member of the general model's GLSL uniform struct
    float T::*number = nullptr;
    int T::*integer = nullptr;
    bool T::*flag = nullptr;
    glm::vec3 T::*vector = nullptr;
    int (*getChoice)(const T&) = nullptr;
    void (*setChoice)(T&, int) = nullptr;
    const char* const* choices = nullptr;
    int choiceCount = 0;
};

namespace fields {

template <class T>
constexpr Field<T> number(const char* key, float T::*m, FieldRange range, const char* doc, const char* unit = "", bool uniform = false) {
    Field<T> f{key, FieldType::Float, FieldRole::Key, range, doc, unit, uniform};
    f.number = m;
    return f;
}
template <class T>
constexpr Field<T> integer(const char* key, int T::*m, FieldRange range, const char* doc, const char* unit = "") {
    Field<T> f{key, FieldType::Int, FieldRole::Key, range, doc, unit};
    f.integer = m;
    return f;
}
template <class T>
constexpr Field<T> flag(const char* key, bool T::*m, const char* doc, bool uniform = false, FieldRole role = FieldRole::Key) {
    Field<T> f{key, FieldType::Bool, role, {}, doc, "", uniform};
    f.flag = m;
    return f;
}
template <class T>
constexpr Field<T> color(const char* key, glm::vec3 T::*m, FieldRange range, const char* doc, bool uniform = false,
                         FieldRole role = FieldRole::Key) {
    Field<T> f{key, FieldType::Color, role, range, doc, "", uniform};
    f.vector = m;
    return f;
}
template <class T>
constexpr Field<T> vec3(const char* key, glm::vec3 T::*m, FieldRange range, const char* doc) {
    Field<T> f{key, FieldType::Vec3, FieldRole::Key, range, doc};
    f.vector = m;
    return f;
}
// A key its block reads by hand, with no member of its own here.
template <class T>
constexpr Field<T> custom(const char* key, FieldType type, const char* doc) { return {key, type, FieldRole::Custom, {}, doc}; }

template <class M>
struct MemberOf;
template <class T, class E>
struct MemberOf<E T::*> {
    using Struct = T;
};

// An enum member whose values are 0.. in the order of `names`.
template <auto Member, std::size_t N>
constexpr Field<typename MemberOf<decltype(Member)>::Struct> choice(const char* key, const char* const (&names)[N], const char* doc,
                                                                     bool uniform = false, FieldRole role = FieldRole::Key) {
    using T = typename MemberOf<decltype(Member)>::Struct;
    Field<T> f{key, FieldType::Enum, role, {0.0, double(N - 1), false, false}, doc, "", uniform};
    f.getChoice = [](const T& t) { return int(t.*Member); };
    f.setChoice = [](T& t, int v) { t.*Member = std::remove_reference_t<decltype(t.*Member)>(v); };
    f.choices = names;
    f.choiceCount = int(N);
    return f;
}

}  // namespace fields

// Calls visit(field, member) for every field of the table that has a member of a plain type,
// member being float&, int&, bool& or glm::vec3& (const when object is): one generic lambda
// serves every type. Enum fields are reached through getChoice/setChoice.
template <class T, std::size_t N, class Object, class Visit>
void forEachMember(const std::array<Field<T>, N>& table, Object& object, Visit&& visit) {
    static_assert(std::is_same_v<std::remove_const_t<Object>, T>, "the table belongs to another struct");
    for (const Field<T>& f : table) {
        if (f.number) visit(f, object.*f.number);
        else if (f.integer) visit(f, object.*f.integer);
        else if (f.flag) visit(f, object.*f.flag);
        else if (f.vector) visit(f, object.*f.vector);
    }
}

// The table's scene-file keys (not the derived fields), in its order: a block's known keys.
template <class T, std::size_t N>
std::vector<std::string> fieldKeys(const std::array<Field<T>, N>& table) {
    std::vector<std::string> keys;
    for (const Field<T>& f : table)
        if (f.role != FieldRole::Derived) keys.emplace_back(f.key);
    return keys;
}

// Exact (==) equality of every member field of the table, nothing else.
template <class T, std::size_t N>
bool fieldsEqual(const std::array<Field<T>, N>& table, const T& a, const T& b) {
    for (const Field<T>& f : table) {
        if (f.number && a.*f.number != b.*f.number) return false;
        if (f.integer && a.*f.integer != b.*f.integer) return false;
        if (f.flag && a.*f.flag != b.*f.flag) return false;
        if (f.vector && a.*f.vector != b.*f.vector) return false;
        if (f.getChoice && f.getChoice(a) != f.getChoice(b)) return false;
    }
    return true;
}

}  // namespace celray
