#pragma once
// The render passes (AOVs) a traced render can write beside its colour image, by the names the
// scene file's "image": {"aovs": [...]} and the passes' multi-layer EXR use
// (tracer/cli/README.md, "Render passes"). R G B A always come first; each name here adds its channels.
#include <array>
#include <string>

namespace celray {

inline constexpr std::array<const char*, 11> kAovPassNames = {
    "Z",           // view depth: distance along the view axis, camera space; +inf on the background
    "N",           // N.X N.Y N.Z: unit view-space shading normal; 0 on the background
    "intensity",   // the toon intensity max(0, N.L) after the shadow test
    "band",        // 0 low, 1 mid, 2 highlight (ToonBand)
    "line",        // feature-line strength, and line.<kind> per kind the scene draws
    "shadow",      // 1 where a shadow ray found the light blocked
    "objectId",    // index into the scene's objects; -1 on the background
    "materialId",  // index into the scene's material names (manifest order); -1 on the background
    "CryptoObject",    // Cryptomatte of the object names
    "CryptoMaterial",  // Cryptomatte of the material names
    "reflection",  // the share of the colour mirrors and glass gave (0 to 1); only in scenes with either
};

inline bool isAovPassName(const std::string& name) {
    for (const char* known : kAovPassNames)
        if (name == known) return true;
    return false;
}

}  // namespace celray
