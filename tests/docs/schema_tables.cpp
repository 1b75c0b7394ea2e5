// The key tables of scenes/README.md, made from the parameter declaration (celray/parameters.hpp).
// Each table sits between `<!-- schema-table BLOCK -->` and `<!-- /schema-table -->` and lists the
// keys of BLOCK ("toon", "toon.rim", "lines", "image.filter"...).
//   schema_tables --check FILE   exit 1, naming the first table that differs, when FILE's tables are not the generated ones
//   schema_tables --write FILE   rewrite FILE's tables (atomically) from the declaration
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <celray/error.hpp>
#include <celray/parameters.hpp>
#include "toon/base/atomic_file.hpp"
#include "toon/shading/field_check.hpp"

using namespace celray;

namespace {

const std::string kOpen = "<!-- schema-table ", kClose = "<!-- /schema-table -->";

std::string typeText(const Parameter& p) {
    switch (p.type) {
        case FieldType::Float: return "number";
        case FieldType::Int: return "integer";
        case FieldType::Bool: return "boolean";
        case FieldType::Color:
        case FieldType::Vec3: return "3 numbers";
        case FieldType::Enum: {
            std::string text;
            for (std::size_t i = 0; i < p.choices.size(); ++i)
                text += std::string(i == 0 ? "" : i + 1 == p.choices.size() ? " or " : ", ") + "`\"" + p.choices[i] + "\"`";
            return text;
        }
        case FieldType::String: return "string";
        case FieldType::List: return "array";
        default: return "object";
    }
}

std::string defaultText(const Parameter& p) {
    if (const auto* number = std::get_if<double>(&p.defaultValue)) return fieldNumberText(*number);
    if (const auto* flag = std::get_if<bool>(&p.defaultValue)) return *flag ? "`true`" : "`false`";
    if (const auto* name = std::get_if<std::string>(&p.defaultValue)) return "`\"" + *name + "\"`";
    if (const auto* v = std::get_if<glm::vec3>(&p.defaultValue))
        return "[" + fieldNumberText(v->x) + ", " + fieldNumberText(v->y) + ", " + fieldNumberText(v->z) + "]";
    return "";
}

std::string rangeText(const Parameter& p) {
    if (p.type == FieldType::Enum || p.type == FieldType::Bool || p.type == FieldType::String || p.type == FieldType::List ||
        p.type == FieldType::Block)
        return "";
    const FieldRange& r = p.range;
    const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
    std::string text;
    if (lo && hi) text = std::string(r.minOpen ? "(" : "[") + fieldNumberText(r.min) + ", " + fieldNumberText(r.max) + (r.maxOpen ? ")" : "]");
    else if (lo) text = (r.minOpen ? "> " : "≥ ") + fieldNumberText(r.min);
    else if (hi) text = (r.maxOpen ? "< " : "≤ ") + fieldNumberText(r.max);
    else text = "finite";
    if ((p.type == FieldType::Color || p.type == FieldType::Vec3) && text != "finite") text = "each " + text;
    if (!p.unit.empty() && p.unit[0] != '(') text += " " + p.unit;
    return text;
}

std::string table(const std::string& block) {
    std::ostringstream out;
    out << "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
    int rows = 0;
    for (const Parameter& p : parameters()) {
        const std::size_t dot = p.key.rfind('.');
        if (p.key.substr(0, dot) != block) continue;
        out << "| `" << p.key.substr(dot + 1) << "` | " << typeText(p) << " | " << defaultText(p) << " | " << rangeText(p) << " | " << p.doc
            << " |\n";
        ++rows;
    }
    if (rows == 0) throw Error("schema-table " + block + ": the declaration has no keys in this block");
    return out.str();
}

// The text with every table regenerated; `first` gets the first block whose table changed.
std::string regenerated(const std::string& text, std::string& first) {
    std::string out;
    std::size_t at = 0;
    for (;;) {
        const std::size_t open = text.find(kOpen, at);
        if (open == std::string::npos) break;
        const std::size_t nameEnd = text.find(" -->\n", open);
        const std::size_t close = text.find(kClose, open);
        if (nameEnd == std::string::npos || close == std::string::npos || close < nameEnd) throw Error("an unclosed schema-table marker");
        const std::string block = text.substr(open + kOpen.size(), nameEnd - open - kOpen.size());
        const std::size_t bodyStart = nameEnd + 5;
        const std::string body = text.substr(bodyStart, close - bodyStart), fresh = table(block);
        if (body != fresh && first.empty()) first = block;
        out += text.substr(at, bodyStart - at) + fresh + kClose;
        at = close + kClose.size();
    }
    return out + text.substr(at);
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc == 3 ? argv[1] : "";
    if (mode != "--check" && mode != "--write") {
        std::cerr << "usage: schema_tables --check|--write FILE\n";
        return 2;
    }
    try {
        std::ifstream in(argv[2], std::ios::binary);
        if (!in) throw Error(std::string(argv[2]) + ": cannot read");
        std::stringstream buffer;
        buffer << in.rdbuf();
        const std::string text = buffer.str();
        if (text.find(kOpen) == std::string::npos) throw Error(std::string(argv[2]) + ": no schema-table markers");
        std::string first;
        const std::string fresh = regenerated(text, first);
        if (mode == "--write") {
            if (fresh != text) writeTextFile(argv[2], fresh);
            return 0;
        }
        if (first.empty()) return 0;
        std::cerr << argv[2] << ": the table of \"" << first << "\" differs from the parameter declaration; run schema_tables --write " << argv[2]
                  << "\n";
        return 1;
    } catch (const Error& e) {
        std::cerr << "celray: " << e.what() << "\n";
        return 1;
    }
}
