#include <celray/scene_file.hpp>
#include <celray/toon_ramp.hpp>

#include <nlohmann/json.hpp>

#include "toon/scene/image_output_keys.hpp"
#include "toon/scene/object_reader.hpp"
#include "toon/scene/scene_aovs.hpp"
#include "toon/scene/scene_json.hpp"
#include "toon/scene/scene_lights.hpp"
#include "toon/scene/scene_lines.hpp"
#include "toon/scene/scene_toon.hpp"

namespace celray {

void readToonBlock(const std::string& jsonText, ToonPreset& toon, const std::string& source, const std::string& where) {
    const json block = parseSceneJson(jsonText, source);
    ToonPreset read = toon;
    readToon(ObjectReader(block, where, source), read, ToonStart::FromSettings);
    if (read.model) loadToonRamp(*read.model);  // a ramp is loaded data: read with the block, not at each render
    toon = std::move(read);
}

void readLinesBlock(const std::string& jsonText, LineStyle& style, const std::string& source, const std::string& where) {
    const json block = parseSceneJson(jsonText, source);
    LineStyle read = style;
    readLineStyle(block, where, source, read, true);
    style = read;
}

Light readLightEntry(const std::string& jsonText, const std::string& source, const std::string& where) {
    const json entry = parseSceneJson(jsonText, source);
    return readLightEntry(ObjectReader(entry, where, source)).light;
}

void readLightsBlock(const std::string& jsonText, Scene& scene) {
    // The list's own reader takes the top level of a file, where "lights" is one key.
    json top = json::object();
    top["lights"] = parseSceneJson(jsonText, scene.source);
    Scene read;
    read.source = scene.source;
    readLights(ObjectReader(top, "", scene.source), read);
    scene.lights = std::move(read.lights);
}

void readImageOutputBlock(const std::string& jsonText, ImageSettings& image, const std::string& source, const std::string& where) {
    const json block = parseSceneJson(jsonText, source);
    const ObjectReader r(block, where, source);
    ImageSettings read = image;
    readImageOutput(r, read);
    if (r.has("aovs")) {
        read.aovs.clear();
        readAovNames(r, read.aovs);
    }
    r.rejectUnknownKeys({"alpha", "colorSpace", "filter", "aovs"});
    image = std::move(read);
}

}  // namespace celray
