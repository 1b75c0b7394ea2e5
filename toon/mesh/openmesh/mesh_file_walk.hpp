#pragma once
// Internal to the mesh file check (mesh_file_check.hpp): reading a file's tokens and numbers the
// way std::istream's operator>> does, so that the walk consumes exactly what OpenMesh's readers
// will, and the per-format walks that use it.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>

namespace celray {

using Fail = std::function<void(const std::string&)>;  // throws; never returns

// Text split as operator>> splits it: runs of bytes between C-locale white space.
class TextCursor {
public:
    TextCursor(const char* begin, const char* end) : p_(begin), end_(end) {}

    // The next token, empty at the end of the data.
    std::string_view token() {
        while (p_ < end_ && isSpace(*p_)) ++p_;
        const char* start = p_;
        while (p_ < end_ && !isSpace(*p_)) ++p_;
        return std::string_view(start, std::size_t(p_ - start));
    }
    // What std::getline consumes: up to and including the next newline.
    std::string_view line() {
        const char* start = p_;
        const void* newline = std::memchr(p_, '\n', std::size_t(end_ - p_));
        p_ = newline ? static_cast<const char*>(newline) + 1 : end_;
        return std::string_view(start, std::size_t(p_ - start));
    }
    const char* position() const { return p_; }
    bool atEnd() const { return p_ >= end_; }

    static bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

private:
    const char* p_;
    const char* end_;
};

enum class NumberToken { Ok, Missing, NotANumber, NonFinite, OutOfRange };

// A token operator>>(float) reads completely without failing: plain decimal, within float range.
// ("1.5abc" would be read as 1.5 and leave "abc" for the next read; "nan", "inf" and 1e39 fail.)
inline NumberToken checkFloatToken(std::string_view t) {
    if (t.empty()) return NumberToken::Missing;
    std::size_t i = 0, digits = 0;
    if (t[i] == '+' || t[i] == '-') ++i;
    const std::size_t mantissa = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) {
        const std::string_view rest = t.substr(mantissa, 3);
        return (rest.size() == 3 && (strncasecmp(rest.data(), "nan", 3) == 0 || strncasecmp(rest.data(), "inf", 3) == 0))
                   ? NumberToken::NonFinite
                   : NumberToken::NotANumber;
    }
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        std::size_t expDigits = 0;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++expDigits;
        if (expDigits == 0) return NumberToken::NotANumber;
    }
    if (i != t.size()) return NumberToken::NotANumber;
    const std::string copy(t);
    return std::isinf(std::strtof(copy.c_str(), nullptr)) ? NumberToken::OutOfRange : NumberToken::Ok;
}

// A token operator>> reads into a 32-bit integer without failing: an optional sign and digits.
// `allowMinus` false for counts, where a minus would wrap to four billion.
inline NumberToken checkIntegerToken(std::string_view t, bool allowMinus, std::uint64_t maxMagnitude,
                                     std::uint64_t* value = nullptr) {
    if (t.empty()) return NumberToken::Missing;
    std::size_t i = 0;
    if (t[0] == '+' || (allowMinus && t[0] == '-')) ++i;
    if (i == t.size()) return NumberToken::NotANumber;
    std::uint64_t v = 0;
    for (; i < t.size(); ++i) {
        if (t[i] < '0' || t[i] > '9') return NumberToken::NotANumber;
        v = v * 10 + std::uint64_t(t[i] - '0');
        if (v > maxMagnitude) return NumberToken::OutOfRange;
    }
    if (value) *value = v;
    return NumberToken::Ok;
}

// "'abc' is not a number" and friends, for messages.
inline std::string describeBadNumber(std::string_view token, NumberToken problem, const char* kind) {
    std::string shown(token.substr(0, 40));
    for (char& c : shown)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    switch (problem) {
        case NumberToken::NonFinite: return "'" + shown + "' is not finite (NaN or inf)";
        case NumberToken::OutOfRange: return "'" + shown + "' is out of range for " + kind;
        default: return "'" + shown + "' is not " + kind;
    }
}

struct MeshFileExtras;

// The per-format walks; each calls fail() with a message on the first problem, and fills
// `materials` (when given) with the faces' slots where the format has them.
// Returns the bytes the reader is to read instead of the file's (a PLY whose vertices carry list
// properties, without them), or "" to read the file as it is.
std::string checkPlyStructure(const char* data, std::size_t size, const Fail& fail, MeshFileExtras* materials);
void checkOffStructure(const char* data, std::size_t size, const Fail& fail);

}  // namespace celray
