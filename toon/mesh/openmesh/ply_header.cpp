#include "toon/mesh/openmesh/ply_header.hpp"

#include <cstring>
#include <utility>

namespace celray::ply {

namespace {


// OpenMesh's get_property_type: the first name in this order that either word matches.
Scalar scalarType(std::string_view a, std::string_view b) {
    static const std::pair<const char*, Scalar> order[] = {
        {"float32", Scalar::Float32}, {"float64", Scalar::Float64}, {"float", Scalar::Float32}, {"double", Scalar::Float64},
        {"int8", Scalar::Int8},       {"uint8", Scalar::UInt8},     {"char", Scalar::Int8},     {"uchar", Scalar::UInt8},
        {"int32", Scalar::Int32},     {"uint32", Scalar::UInt32},   {"int", Scalar::Int32},     {"uint", Scalar::UInt32},
        {"int16", Scalar::Int16},     {"uint16", Scalar::UInt16},   {"short", Scalar::Int16},   {"ushort", Scalar::UInt16}};
    for (const auto& [name, type] : order)
        if (a == name || b == name) return type;
    return Scalar::Unknown;
}

}  // namespace

std::uint64_t sizeOf(Scalar s) {
    switch (s) {
        case Scalar::Int8: case Scalar::UInt8: return 1;
        case Scalar::Int16: case Scalar::UInt16: return 2;
        case Scalar::Float64: return 8;
        default: return 4;
    }
}

bool isFloat(Scalar s) { return s == Scalar::Float32 || s == Scalar::Float64; }




namespace {

Role roleOf(const std::string& element, const Property& p) {
    if (p.list) return element == "face" && (p.name == "vertex_index" || p.name == "vertex_indices") ? Role::Corners : Role::Skipped;
    static const char* vertexFloats[] = {"x", "y", "z", "nx", "ny", "nz", "u", "s", "v", "t"};
    static const char* vertexColours[] = {"red", "green", "blue", "diffuse_red", "diffuse_green", "diffuse_blue", "alpha"};
    static const char* faceColours[] = {"red", "green", "blue", "alpha"};
    auto colour = [&] { return p.type == Scalar::Float32 ? Role::Float : Role::Integer; };
    if (element == "vertex") {
        for (const char* n : vertexFloats) if (p.name == n) return Role::Float;
        for (const char* n : vertexColours) if (p.name == n) return colour();
    } else if (element == "face") {
        for (const char* n : faceColours) if (p.name == n) return colour();
        if (p.name == "material_index" && !isFloat(p.type)) return Role::Slot;  // a float one stays skipped, as before
    }
    return Role::Skipped;
}


}  // namespace

std::string quoted(std::string_view s) { return "\"" + std::string(s.substr(0, 40)) + "\""; }

bool parseHeader(const char* data, std::size_t size, Header& header, const Fail& fail) {
    TextCursor in(data, data + size);
    std::string_view first = in.line();
    while (!first.empty() && TextCursor::isSpace(first.back())) first.remove_suffix(1);
    while (!first.empty() && TextCursor::isSpace(first.front())) first.remove_prefix(1);
    if (first != "ply" && first != "PLY") return false;
    auto need = [&](const char* what) {
        const std::string_view t = in.token();
        if (t.empty()) fail(std::string("the PLY header ends inside ") + what + " (no end_header line)");
        return t;
    };
    need("the format line");
    const std::string_view format = need("the format line");
    const std::string_view version = need("the format line");
    if (checkFloatToken(version) != NumberToken::Ok) fail("PLY header: format version " + quoted(version) + " is not a number");
    if (format == "binary_little_endian" || format == "binary_big_endian") header.binary = true, header.bigEndian = format == "binary_big_endian";
    else if (format != "ascii")
        fail("PLY header: format " + quoted(format) + " is none of ascii, binary_little_endian, binary_big_endian");

    for (;;) {
        const char* before = in.position();
        const std::string_view keyword = in.token();
        if (keyword.empty()) fail("the PLY header has no end_header line");
        if (keyword == "end_header") {
            // The reader seeks to 12 bytes past where it stood before reading "end_header" (14 for CR LF).
            const std::size_t at = std::size_t(before - data);
            header.body = header.binary ? data + std::min(size, at + ((size - at >= 2 && before[0] == '\r' && before[1] == '\n') ? 14 : 12))
                                        : in.position();
            return true;
        }
        if (keyword == "comment") {
            in.line();
        } else if (keyword == "element") {
            Element e;
            e.name = std::string(need("an element line"));
            const std::string_view count = need("an element line");
            const NumberToken r = checkIntegerToken(count, false, UINT32_MAX, &e.count);
            if (r != NumberToken::Ok) fail("PLY header: element " + e.name + " count " + describeBadNumber(count, r, "a count"));
            // Every instance takes at least one byte or token; more than that cannot be real, and the
            // reader would loop over it even with no properties to read.
            if (e.count > size)
                fail("PLY header declares " + std::to_string(e.count) + " " + e.name + " elements, more than a file of " +
                     std::to_string(size) + " bytes can hold");
            header.elements.push_back(std::move(e));
        } else if (keyword == "property") {
            if (header.elements.empty()) fail("PLY header: a property comes before any element");
            Element& e = header.elements.back();
            Property p;
            const std::string_view word = need("a property line");
            if (word == "list") {
                const std::string_view countType = need("a property line");
                const std::string_view entryType = need("a property line");
                p.name = std::string(need("a property line"));
                p.list = true;
                if (countType == "uint8" || countType == "uchar") p.countType = Scalar::UInt8;
                else if (countType == "uint16") p.countType = Scalar::UInt16;
                else if (countType == "int") p.countType = Scalar::Int32;
                else fail("PLY header: list " + p.name + " counts its entries as " + std::string(countType) +
                          "; the reader takes uchar, uint8, uint16 or int");
                p.type = scalarType(entryType, entryType);
                if (p.type == Scalar::Unknown) fail("PLY header: list " + p.name + " has unknown entry type " + quoted(entryType));
                p.role = roleOf(e.name, p);
                if (p.role == Role::Corners) {
                    if (!isFloat(p.type)) e.properties.clear();  // the reader drops face properties declared before the corners
                    else fail("PLY header: face " + p.name + " holds " + std::string(entryType) + " values; vertex indices must be integers");
                }
            } else {
                const std::string_view second = need("a property line");
                p.type = scalarType(word, second);
                if (p.type == Scalar::Unknown) fail("PLY header: property " + quoted(std::string(word) + " " + std::string(second)) + " has no known type");
                p.name = std::string(scalarType(word, "") != Scalar::Unknown ? second : word);
                p.role = roleOf(e.name, p);
                // Binary values the reader cannot convert are not consumed, and everything after them is misread.
                if (header.binary && p.role == Role::Float && !isFloat(p.type))
                    fail("binary PLY: " + e.name + " property " + p.name + " is stored as an integer type; it must be float or double");
                if (header.binary && p.role == Role::Integer && isFloat(p.type))
                    fail("binary PLY: " + e.name + " colour " + p.name + " is stored as double; colours must be float or integers");
            }
            e.properties.push_back(std::move(p));
        }
        // Any other word is ignored by the reader, one word at a time.
    }
}

}  // namespace celray::ply
