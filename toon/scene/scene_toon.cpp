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
    if (r.has("lighting")) {
        std::string mode;
        r.string("lighting", mode);
        if (!parseLightingMode(mode, toon.lighting)) r.fail(r.join("lighting"), "expected \"seed\" or \"point\", got \"" + mode + "\"");
    }
    readFields(r, kToonFields, toon);
    r.boolean("silhouetteLine", toon.silhouetteLine);
    readToonModel(r, toon);
    std::vector<std::string> known = {"preset", "lighting"};
    for (const std::string& key : fieldNames(kToonFields)) known.push_back(key);
    known.push_back("silhouetteLine");
    known.insert(known.end(), toonModelKeys().begin(), toonModelKeys().end());
    r.rejectUnknownKeys(known);
}

}  // namespace celray
