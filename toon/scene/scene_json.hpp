#pragma once
// A scene file's text to JSON, stricter than the JSON standard in the one way a hand-edited scene
// needs: a key given twice in one object is an error, not "the last one wins" (a scene that sets
// "samples" twice would otherwise render with whichever the editor happened to leave last).
#include <string>

#include <nlohmann/json.hpp>

namespace celray {

// Throws Error("<source>: malformed JSON: parse error at line L, column C: ...") for text that
// is not JSON, and Error("<source>: <key path>: duplicate key (lines A and B)") for a repeated key.
nlohmann::json parseSceneJson(const std::string& text, const std::string& source);

}  // namespace celray
