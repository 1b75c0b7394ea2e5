#pragma once
// Internal to the MTL step (obj_materials.cpp): an MTL library cut into pieces of a few thousand
// materials, so that tinyobjloader, which keeps every material of what it reads (1.9 KB each) until
// it returns, holds one piece at a time: 400,000 materials held 1 GB at once.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace celray {

constexpr std::size_t kMtlMaterialsPerPiece = 4096;

// Each piece's text, read by tinyobjloader, gives the materials the whole text gives, in order, with
// the same values. Cuts fall only where a line starts that tinyobjloader takes for "newmtl NAME"
// (it flushes the material before it there, as at a piece's end). The one state its reader carries
// across a "newmtl", whether a "Kd" line came before (a "map_Kd" without "Kd" is then not given
// its 0.6 grey), is handed to a piece by a leading "Kd" line, which sets it on the unnamed
// material the piece's first "newmtl" discards. A text of few materials is one piece, unchanged.
std::vector<std::string> mtlPieces(std::string_view text, std::size_t materialsPerPiece = kMtlMaterialsPerPiece);

}  // namespace celray
