#pragma once
// Blocks of a scene file read one at a time by the scene file's own reader: the same keys, defaults,
// checks and one-line messages ("<source>: <where>.<key>: <what is wrong>"; scenes/README.md).
// For a host that takes these settings in another form and should refuse what a file refuses, in
// the file's words: the Python module writes its arguments as the block's JSON and reads it here.
// Each function changes its target only when the whole block is valid.
#include <string>

#include <celray/lights.hpp>
#include <celray/scene.hpp>
#include <celray/toon_preset.hpp>

namespace celray {

// The keys of a "toon" block present in `jsonText` over `toon`, each overriding what `toon` has as
// a file's keys override its preset: "preset" (when given, the settings start again from that
// preset), "lighting", the numbers, "silhouetteLine", and the general model's keys (bands, ramp,
// softness, shadowColor, shadowTint, highlight, rim). A ramp's file is relative to `source`'s
// folder. `where` names the block in messages ("toon"; "" for a block standing alone).
void readToonBlock(const std::string& jsonText, ToonPreset& toon, const std::string& source, const std::string& where);

// One entry of a "lights" list alone, with the checks every entry gets (validateLight); which
// entry is the key ("key", "ambientStrength" on the key only) comes with the list.
Light readLightEntry(const std::string& jsonText, const std::string& source, const std::string& where);

// A "lights" list (`jsonText` is its array) replaces scene.lights, the key light first. Messages
// start with scene.source and name "lights[i]" (the file's index), as a file's do.
void readLightsBlock(const std::string& jsonText, Scene& scene);

// The output keys of an "image" block present in `jsonText` over `image`: "alpha", "colorSpace",
// "filter" (a filter without "width" gets its type's default) and "aovs" (replacing the list).
// The image's other keys (size, samples, background) are not read here.
void readImageOutputBlock(const std::string& jsonText, ImageSettings& image, const std::string& source, const std::string& where);

}  // namespace celray
