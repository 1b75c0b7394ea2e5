#include <celray/toon_ramp.hpp>

#include <celray/error.hpp>
#include <celray/image_file.hpp>

namespace celray {

namespace {

std::vector<glm::vec3> readRampTexels(const std::string& path) {
    const Image8 image = readImage8(path);
    if (image.width != 1 && image.height != 1)
        throw fileError(path, "a toon ramp is a 1-D image (N x 1 or 1 x N pixels), this one is " + std::to_string(image.width) +
                                            " x " + std::to_string(image.height));
    const int n = image.width * image.height;
    if (n < 1 || n > kMaxRampTexels)
        throw fileError(path, "a toon ramp has 1 to " + std::to_string(kMaxRampTexels) + " texels, this one " + std::to_string(n));
    if (image.channels < 1) throw fileError(path, "the image has no channels");
    std::vector<glm::vec3> texels;
    for (int i = 0; i < n; ++i) {
        const std::uint8_t* p = image.width == 1 ? image.at(0, i) : image.at(i, 0);
        // Grey images give the same level to all three channels; alpha is not read.
        const bool grey = image.channels < 3;
        texels.emplace_back(float(p[0]) / 255.0f, float(p[grey ? 0 : 1]) / 255.0f, float(p[grey ? 0 : 2]) / 255.0f);
    }
    return texels;
}

}  // namespace

void setToonRamp(ToonModel& model, const std::string& path) {
    std::vector<glm::vec3> texels = readRampTexels(path);
    model.rampPath = path;
    model.ramp = std::move(texels);
    model.bands.clear();
}

void loadToonRamp(ToonModel& model) {
    if (model.rampPath.empty() || !model.ramp.empty()) return;
    model.ramp = readRampTexels(model.rampPath);
}

}  // namespace celray
