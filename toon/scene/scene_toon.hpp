#pragma once
// Private to toon/scene: the scene file's "toon" block (scenes/README.md, "toon").
#include <celray/toon_preset.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// Where a "toon" block's keys start from: a file's block always from its preset ("preset", else
// the settings' own name: a fresh scene's is the seed's), a block read over settings already made
// (readToonBlock, celray/scene_file.hpp) from those settings unless it names a preset.
enum class ToonStart { FromPreset, FromSettings };

// Reads the block's keys over `toon`: the preset, "lighting", the numbers, "silhouetteLine" and
// the general model's keys; any other key is unknown.
void readToon(const ObjectReader& r, ToonPreset& toon, ToonStart start);

}  // namespace celray
