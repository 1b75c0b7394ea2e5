#include "toon/scene/scene_toon.hpp"

#include <string>
#include <vector>

#include <celray/error.hpp>

#include "toon/scene/field_reader.hpp"
#include "toon/scene/scene_toon_model.hpp"
#include "toon/shading/setting_names.hpp"

namespace celray {

void readToon(const ObjectReader& r, ToonPreset& toon, ToonStart start) {
    std::string name = toon.name;
    r.string("preset", name);
    if (start == ToonStart::FromPreset || r.has("preset")) {
        try {
            toon = presetByName(name);
        } catch (const Error& e) {
            r.fail(r.join("preset"), e.what());
        }
    }
    readFields(r, kToonPresetFields, toon);
    readToonModel(r, toon);
    std::vector<std::string> known = fieldKeys(kToonPresetFields);
    for (const std::string& key : fieldKeys(kToonModelFields)) known.push_back(key);
    r.rejectUnknownKeys(known);
}

}  // namespace celray
