// printable() and echoed() of celray/error.hpp: input made safe to quote in a one-line message.
#include <celray/error.hpp>

#include <cstdint>
#include <cstdio>

namespace celray {

namespace {

// The length of the well-formed UTF-8 sequence at `at` (no overlong forms, no surrogates), or 0.
std::size_t sequenceLength(std::string_view text, std::size_t at, std::uint32_t& codePoint) {
    const auto byte = [&](std::size_t i) { return std::uint8_t(text[at + i]); };
    const std::uint8_t lead = byte(0);
    std::size_t length = 0;
    std::uint32_t minimum = 0;
    if (lead < 0x80) {
        codePoint = lead;
        return 1;
    } else if ((lead & 0xE0) == 0xC0) {
        length = 2, minimum = 0x80, codePoint = lead & 0x1Fu;
    } else if ((lead & 0xF0) == 0xE0) {
        length = 3, minimum = 0x800, codePoint = lead & 0x0Fu;
    } else if ((lead & 0xF8) == 0xF0) {
        length = 4, minimum = 0x10000, codePoint = lead & 0x07u;
    } else {
        return 0;
    }
    if (at + length > text.size()) return 0;
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(i) & 0xC0) != 0x80) return 0;
        codePoint = (codePoint << 6) | (byte(i) & 0x3Fu);
    }
    if (codePoint < minimum || codePoint > 0x10FFFF || (codePoint >= 0xD800 && codePoint <= 0xDFFF)) return 0;
    return length;
}

void appendEscape(std::string& out, std::uint8_t byte) {
    switch (byte) {
        case '\n': out += "\\n"; return;
        case '\r': out += "\\r"; return;
        case '\t': out += "\\t"; return;
        case '\0': out += "\\0"; return;
        default: {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", unsigned(byte));
            out += hex;
        }
    }
}

// Appends at most `limit` characters of `text` made printable; returns whether all of it fitted.
bool appendPrintable(std::string& out, std::string_view text, std::size_t limit) {
    std::size_t characters = 0;
    for (std::size_t at = 0; at < text.size();) {
        if (characters == limit) return false;
        std::uint32_t codePoint = 0;
        const std::size_t length = sequenceLength(text, at, codePoint);
        const bool control = codePoint < 0x20 || codePoint == 0x7F || (codePoint >= 0x80 && codePoint <= 0x9F);
        if (length == 0 || control) {
            // Every byte of the sequence escaped (a C1 control is two bytes in UTF-8).
            for (std::size_t i = 0; i < (length == 0 ? 1 : length); ++i) appendEscape(out, std::uint8_t(text[at + i]));
            at += length == 0 ? 1 : length;
        } else {
            out.append(text.substr(at, length));
            at += length;
        }
        ++characters;
    }
    return true;
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    appendPrintable(out, text, std::string_view::npos);
    return out;
}

std::string echoed(std::string_view input) {
    std::string out;
    if (!appendPrintable(out, input, kEchoedCharacters)) out += "\xE2\x80\xA6";  // U+2026, the ellipsis
    return out;
}

}  // namespace celray
