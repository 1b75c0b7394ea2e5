#include "toon/scene/image_output_keys.hpp"

#include <string>

#include "toon/scene/field_reader.hpp"
#include "toon/scene/image_output_names.hpp"

namespace celray {

// The generic keys of the image block (the table in celray/scene.hpp) and its "filter" block
// (celray/image_output.hpp); the size and samples keys appear only in a scene file's block.
void readImageOutput(const ObjectReader& r, ImageSettings& image) {
    readFields(r, kImageFields, image);
    if (!r.has("filter")) return;
    const ObjectReader f(r.at("filter"), r.join("filter"), r.source());
    PixelFilter filter;  // a block given starts from box, whatever was set before
    readField(f, kFilterFields[0], filter);
    filter.width = defaultFilterWidth(filter.type);
    readField(f, kFilterFields[1], filter);
    const std::string bad = checkFilterWidth(filter.width);
    if (!bad.empty()) f.fail(f.join("width"), bad);
    f.rejectUnknownKeys(fieldKeys(kFilterFields));
    image.filter = filter;
}

}  // namespace celray
