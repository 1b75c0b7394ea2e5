#pragma once
// A float image of named channels, such as the render passes (AOVs) of one frame in one
// multi-layer OpenEXR file. Channel names follow OpenEXR's convention: "layer.channel" ("N.X",
// "CryptoObject00.R"), a bare name for the default layer ("R", "Z"). Written and read through the
// image module (OpenImageIO), atomically like every celray output.
#include <string>
#include <utility>
#include <vector>

namespace celray {

struct ChannelImage {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;          // one per channel, in file order
    std::vector<std::vector<float>> planes;  // planes[c]: width * height values of names[c], top row first
    std::vector<std::pair<std::string, std::string>> attributes;  // string header attributes

    // The plane of a channel, or null when there is none of that name.
    const std::vector<float>* find(const std::string& name) const;
    // The value of a string attribute, or "" when absent.
    std::string attribute(const std::string& name) const;
    std::vector<float>& add(const std::string& name);  // a new zero plane
    // A plane made elsewhere, moved in (width * height values); no copy.
    std::vector<float>& add(const std::string& name, std::vector<float>&& plane);
};

// Writes an .exr (the only format with named channels here). Throws Error("<path>: ...") on
// failure; the target is then untouched.
void writeChannelImage(const ChannelImage& image, const std::string& path);

// Reads every channel and string attribute of a float image file. Throws Error("<path>: ...").
ChannelImage readChannelImage(const std::string& path);

}  // namespace celray
