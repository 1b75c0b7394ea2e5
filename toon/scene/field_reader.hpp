#pragma once
// Private to toon/scene: reads the keys of a field table (celray/parameter_table.hpp) from one
// JSON object, in the table's order so the first bad key is the one reported. Shape and type only:
// the ranges are the validate functions' (validateToonModel, validateLineStyle, ...).
#include <array>
#include <cstddef>
#include <string>
#include <type_traits>

#include <celray/parameter_table.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// "expected \"a\", \"b\" or \"c\", got \"x\"" for an enum field.
template <class T>
std::string choiceExpected(const Field<T>& f) {
    std::string text = "expected ";
    for (int i = 0; i < f.choiceCount; ++i)
        text += std::string(i == 0 ? "" : i + 1 == f.choiceCount ? " or " : ", ") + "\"" + f.choices[i] + "\"";
    return text;
}

template <class T>
void readField(const ObjectReader& r, const Field<T>& f, T& out) {
    const char* key = f.key;
    if (!r.has(key)) return;
    switch (f.type) {
        case FieldType::Float: r.number(key, out.*f.number); break;
        case FieldType::Int: r.integer(key, out.*f.integer); break;
        case FieldType::Bool: r.boolean(key, out.*f.flag); break;
        case FieldType::Color:
        case FieldType::Vec3: r.vec3(key, out.*f.vector); break;
        case FieldType::Enum: {
            std::string name;
            r.string(key, name);
            for (int i = 0; i < f.choiceCount; ++i)
                if (name == f.choices[i]) return f.setChoice(out, i);
            r.fail(r.join(key), choiceExpected(f) + ", got \"" + name + "\"");
        }
        default: break;
    }
}

// Every generically read key of the table (role Key); Custom keys are their block reader's.
template <class T, std::size_t N>
void readFields(const ObjectReader& r, const std::array<Field<T>, N>& table, T& out) {
    for (const Field<T>& f : table)
        if (f.role == FieldRole::Key) readField(r, f, out);
}

// The field of the table with this key (it must be there).
template <class T, std::size_t N>
const Field<T>& fieldOf(const std::array<Field<T>, N>& table, const char* key) {
    for (const Field<T>& f : table)
        if (std::string(f.key) == key) return f;
    throw Error(std::string("no field ") + key);
}

}  // namespace celray
