#include "toon/scene/image_output_keys.hpp"

#include <string>

#include "toon/scene/image_output_names.hpp"

namespace celray {

// "alpha", "colorSpace" and "filter" of the image block (celray/image_output.hpp).
void readImageOutput(const ObjectReader& r, ImageSettings& image) {
    r.boolean("alpha", image.alpha);
    if (r.has("colorSpace")) {
        std::string name;
        r.string("colorSpace", name);
        if (!parseColorSpace(name, image.colorSpace)) r.fail(r.join("colorSpace"), "expected \"raw\" or \"srgb\", got \"" + name + "\"");
    }
    if (!r.has("filter")) return;
    const ObjectReader f(r.at("filter"), r.join("filter"), r.source());
    std::string type = "box";
    f.string("type", type);
    if (!parseFilterType(type, image.filter.type))
        f.fail(f.join("type"), "expected \"box\", \"gaussian\" or \"blackman-harris\", got \"" + type + "\"");
    image.filter.width = defaultFilterWidth(image.filter.type);
    f.number("width", image.filter.width);
    const std::string bad = checkFilterWidth(image.filter.width);
    if (!bad.empty()) f.fail(f.join("width"), bad);
    f.rejectUnknownKeys({"type", "width"});
}

}  // namespace celray
