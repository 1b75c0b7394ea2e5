#include "toon/mesh/obj/mtl_pieces.hpp"

namespace celray {

namespace {

bool spaceOrTab(char c) { return c == ' ' || c == '\t'; }

// A line as tinyobjloader's MTL reader looks at it: trailing spaces and tabs trimmed, then leading.
std::string_view statement(std::string_view line) {
    while (!line.empty() && spaceOrTab(line.back())) line.remove_suffix(1);
    while (!line.empty() && spaceOrTab(line.front())) line.remove_prefix(1);
    return line;
}

// "newmtl" and a name: the reader's test (a space or tab after the keyword), with a name that is
// not empty (text after it, and no NUL byte, where its C-string name would end).
bool startsMaterial(std::string_view s) {
    return s.size() > 7 && s.compare(0, 6, "newmtl") == 0 && spaceOrTab(s[6]) && s.find('\0') == std::string_view::npos;
}

bool setsDiffuse(std::string_view s) { return s.size() >= 3 && s[0] == 'K' && s[1] == 'd' && spaceOrTab(s[2]); }

}  // namespace

std::vector<std::string> mtlPieces(std::string_view text, std::size_t materialsPerPiece) {
    struct Cut {
        std::size_t at;
        bool diffuseBefore;
    };
    std::vector<Cut> cuts{{0, false}};
    std::size_t materials = 0;
    bool diffuseSeen = false;
    // Lines end at "\n", "\r" or "\r\n", as the reader's safeGetline ends them.
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        const std::string_view line = statement(text.substr(start, end - start));
        if (startsMaterial(line) && materials++ > 0 && (materials - 1) % materialsPerPiece == 0) cuts.push_back({start, diffuseSeen});
        diffuseSeen = diffuseSeen || setsDiffuse(line);
        start = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
    }
    std::vector<std::string> pieces;
    for (std::size_t i = 0; i < cuts.size(); ++i) {
        const std::size_t end = i + 1 < cuts.size() ? cuts[i + 1].at : text.size();
        pieces.push_back((cuts[i].diffuseBefore ? "Kd 0 0 0\n" : "") + std::string(text.substr(cuts[i].at, end - cuts[i].at)));
    }
    return pieces;
}

}  // namespace celray
