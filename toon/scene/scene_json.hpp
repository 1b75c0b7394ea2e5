#pragma once
// A scene file's text to JSON, stricter than the JSON standard in the one way a hand-edited scene
// needs: a key given twice in one object is an error, not "the last one wins" (a scene that sets
// "samples" twice would otherwise render with whichever the editor happened to leave last).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace celray {

// A scene nests a few levels (objects, a material, a colour); this bounds what the parse of a
// hostile file can cost.
constexpr std::size_t kMaxSceneJsonDepth = 256;

// Throws Error("<source>: JSON nested N levels deep (line L), ...") for nesting deeper than
// kMaxSceneJsonDepth, Error("<source>: malformed JSON: parse error at line L, column C: ...") for text that
// is not JSON, and Error("<source>: <key path>: duplicate key (lines A and B)") for a repeated key.
nlohmann::json parseSceneJson(const std::string& text, const std::string& source);

}  // namespace celray
