#pragma once
// Private to toon/scene: reads the numeric fields of a table (toon/shading/toon_fields.hpp) from
// one JSON object, in the table's order so the first bad key is the one reported.
#include <array>
#include <cstddef>
#include <type_traits>

#include "toon/scene/object_reader.hpp"
#include "toon/shading/toon_fields.hpp"

namespace celray {

template <class T, std::size_t N>
void readFields(const ObjectReader& r, const std::array<Field<T>, N>& table, T& out) {
    forEachField(table, out, [&](const char* name, auto& member) {
        if constexpr (std::is_same_v<std::decay_t<decltype(member)>, float>)
            r.number(name, member);
        else
            r.vec3(name, member);
    });
}

}  // namespace celray
