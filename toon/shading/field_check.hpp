#pragma once
// The ranges of a field table (celray/parameter_table.hpp) checked against a struct: what the
// validate functions call, so a value out of range is refused with the field's key path whether it
// came from a scene file, a host program or Python.
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include <celray/error.hpp>
#include <celray/parameter_table.hpp>

namespace celray {

// Whether a value lies in the range (NaN and infinities never do).
bool inFieldRange(const FieldRange& range, double value);
// "must be between 0 and 1", "must be 0 or more", "must be in [0, 1)", "must be finite", with the
// unit after the range; vectors say "components must be ...".
std::string fieldRangeText(const FieldRange& range, FieldType type, const char* unit);
// A number as messages and docs write it: 0.25, 64, 1e-6.
std::string fieldNumberText(double value);

// Throws fileError(source, "<path>.<key>: <range text>") when the field's value is out of range.
template <class T>
void checkField(const Field<T>& f, const T& object, const std::string& source, const std::string& path, const char* key = nullptr) {
    bool ok = true;
    if (f.number) ok = inFieldRange(f.range, object.*f.number);
    else if (f.integer) ok = inFieldRange(f.range, object.*f.integer);
    else if (f.vector)
        for (int c = 0; c < 3; ++c) ok = ok && inFieldRange(f.range, (object.*f.vector)[c]);
    else if (f.getChoice) ok = inFieldRange(f.range, f.getChoice(object));
    if (ok) return;
    const std::string name = key ? key : f.key;
    throw fileError(source, (path.empty() ? name : path + "." + name) + ": " + fieldRangeText(f.range, f.type, f.unit));
}

// Every field of the table that has a member (Custom keys too: their blocks' readers set them).
template <class T, std::size_t N>
void checkFields(const std::array<Field<T>, N>& table, const T& object, const std::string& source, const std::string& path) {
    for (const Field<T>& f : table) checkField(f, object, source, path);
}

}  // namespace celray
