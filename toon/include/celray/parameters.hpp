#pragma once
// The look's parameters as hosts see them: every scene-file key the field tables declare
// (parameter_table.hpp), read-only, for a program, the Python module (celray.schema()) and the
// Blender add-on to build their settings from. The tables are the single declaration; this list is
// made from them once.
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include <celray/parameter_table.hpp>

namespace celray {

struct Parameter {
    std::string key;   // the scene file's key path: "toon.rim.power", "lines.width", "image.samples"
    FieldType type;
    // The struct's own default (a default-constructed struct's value; a choice's name for an
    // enum); none for String, List and Block keys and for toon.preset's "seed".
    std::variant<std::monostate, double, bool, std::string, glm::vec3> defaultValue;
    FieldRange range;  // each component's, for a colour or vector
    std::string unit;  // "pixels", "degrees", or empty
    std::string doc;   // one line
    std::vector<std::string> choices;  // an enum's names (toon.preset: the built-in presets)
    std::string uniform;  // the GLSL uniform that carries it (toon.frag), empty when none
    // Read by its block by hand rather than on its own: one of a choice between keys (shadowColor
    // or shadowTint, a highlight's color or multiplier), a list or a nested block.
    bool custom = false;
};

// Every parameter, block by block (toon, toon.bands[], toon.highlight, toon.rim, lines, image,
// image.filter), each block's keys in the order the scene file documents them. Lights are not in
// it yet; a light's table joins the same way.
const std::vector<Parameter>& parameters();

// The parameter with this key path, or nullptr.
const Parameter* findParameter(const std::string& key);

// "float", "int", "bool", "color", "vec3", "enum", "string", "list", "block".
const char* fieldTypeName(FieldType type);

}  // namespace celray
