#pragma once
// Private to toon/scene: the general toon model's keys of the "toon" block (bands, ramp,
// softness, shadowColor, shadowTint, highlight, rim), read strictly over what the preset set.
#include <string>
#include <vector>

#include <celray/toon_preset.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// The keys readToonModel() reads, for the block's known-key list.
const std::vector<std::string>& toonModelKeys();

// Reads the keys present in `r` into toon.model; any of them turns the model on. The ramp's file
// is only named here (relative to the scene file); both back ends read it when a render starts.
void readToonModel(const ObjectReader& r, ToonPreset& toon);

}  // namespace celray
