// write_image, read_image and read_passes: NumPy arrays to image files and back, through the public image-file
// API (so the formats, the 8-bit rounding and the atomic write are exactly `celray render`'s).
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl/filesystem.h>

#include <celray/error.hpp>
#include <celray/channel_image.hpp>
#include <celray/image_file.hpp>
#include <celray/scene.hpp>
#include "tracer/python/bindings.hpp"
#include "tracer/python/image_binding.hpp"
#include "tracer/python/image_settings.hpp"
#include "tracer/python/python_values.hpp"

namespace celray::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using ByteArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// (height, width, channels) with 3 or 4 channels; the message names the path being written.
void checkImageShape(const py::array& array, const std::string& what) {
    if (array.ndim() != 3 || (array.shape(2) != 3 && array.shape(2) != 4) || array.shape(0) < 1 || array.shape(1) < 1)
        throw Error(what + ": expected an image array of shape (height, width, 3 or 4), got shape " + shapeText(array));
}

// write_image's alpha and color_space as an encoding, read as the image block's "alpha" and
// "colorSpace" (the message starts with the path); none when neither is given.
std::optional<ImageEncoding> encodingOf(const py::object& alpha, const py::object& colorSpace, const std::string& target) {
    if (alpha.is_none() && colorSpace.is_none()) return std::nullopt;
    ImageSettings image;
    py::dict keys;
    keys["alpha"] = alpha;
    keys["colorSpace"] = colorSpace;
    readImageKeys(image, target, keys);
    ImageEncoding encoding;
    encoding.alpha = image.alpha;
    encoding.colorSpace = image.colorSpace;
    return encoding;
}

void writeArray(const py::object& value, const std::filesystem::path& path, const py::object& alpha, const py::object& colorSpace) {
    const std::string target = path.string();
    const std::string what = echoed(target);
    const py::array array = asArray(value);
    checkImageShape(array, what);
    const std::optional<ImageEncoding> encoding = encodingOf(alpha, colorSpace, target);
    const int height = int(array.shape(0)), width = int(array.shape(1)), channels = int(array.shape(2));
    const char kind = array.dtype().kind();
    if (kind == 'u' && array.dtype().itemsize() == 1) {
        if (encoding)
            throw Error(what + ": alpha and color_space encode a float image (as render returns it); a uint8 image is written as it is");
        // 8-bit values are written as they are (what read_image returns, or a host's own RGBA8).
        const ByteArray bytes = ByteArray::ensure(array);
        Image8 image;
        image.width = width;
        image.height = height;
        image.channels = channels;
        image.pixels.assign(bytes.data(), bytes.data() + bytes.size());
        py::gil_scoped_release release;
        writeImage(image, target);
        return;
    }
    if (kind != 'f') throw Error(what + ": expected a float image (as render returns) or uint8, got dtype " + std::string(py::str(array.dtype())));
    const FloatArray floats = FloatArray::ensure(array);
    Image image(width, height);
    const float* data = floats.data();
    if (channels == 4) {
        std::memcpy(image.color.data(), data, image.color.size() * sizeof(glm::vec4));
    } else {
        for (std::size_t i = 0; i < image.color.size(); ++i) image.color[i] = glm::vec4(data[3 * i], data[3 * i + 1], data[3 * i + 2], 1.0f);
    }
    py::gil_scoped_release release;  // PNG encoding takes a while at high resolutions
    if (encoding) writeImage(image, target, *encoding);
    else writeImage(image, target);
}

py::dict readPasses(const std::filesystem::path& path, const py::object& headerOut) {
    if (!headerOut.is_none() && !py::isinstance<py::dict>(headerOut))
        throw py::type_error(echoed(path.string()) + ": header: expected None or a dict to fill");
    ChannelImage passes;
    {
        py::gil_scoped_release release;
        passes = readChannelImage(path.string());
    }
    if (!headerOut.is_none()) {
        py::dict header = headerOut.cast<py::dict>();
        for (const auto& [name, value] : passes.attributes) header[py::str(name)] = value;
    }
    return passesToDict(std::move(passes));
}

py::array readArray(const std::filesystem::path& path) {
    Image8 image;
    {
        py::gil_scoped_release release;
        image = readImage8(path.string());
    }
    ByteArray array({image.height, image.width, image.channels});
    std::memcpy(array.mutable_data(), image.pixels.data(), image.pixels.size());
    return std::move(array);
}

}  // namespace

py::array imageToArray(Image image) {
    auto* owned = new Image(std::move(image));
    py::capsule owner(owned, [](void* p) { delete static_cast<Image*>(p); });
    const py::ssize_t w = owned->width, h = owned->height;
    const py::ssize_t f = sizeof(float);
    return py::array_t<float>({h, w, py::ssize_t(4)}, {w * 4 * f, 4 * f, f}, reinterpret_cast<const float*>(owned->color.data()), owner);
}

py::dict passesToDict(ChannelImage passes) {
    auto* owned = new ChannelImage(std::move(passes));
    py::capsule owner(owned, [](void* p) { delete static_cast<ChannelImage*>(p); });
    const py::ssize_t w = owned->width, h = owned->height;
    const py::ssize_t f = sizeof(float);
    py::dict out;
    for (std::size_t c = 0; c < owned->names.size(); ++c)
        out[py::str(owned->names[c])] = py::array_t<float>({h, w}, {w * f, f}, owned->planes[c].data(), owner);
    return out;
}

void bindImages(py::module_& m) {
    m.def("write_image", &writeArray, py::arg("image"), py::arg("path"), py::kw_only(), py::arg("alpha") = py::none(),
          py::arg("color_space") = py::none(),
          R"(Writes an image array to a file, the format by the extension, as `celray render` writes it.

image: float (height, width, 4) as render returns it (or 3 channels, alpha 1), or uint8 (height,
width, 3 or 4). .png .tif .jpg get 8-bit values clamped and rounded exactly as an RGBA8
framebuffer holds them; .exr keeps the float values (RGBA), .hdr float RGB. The file is
written to a temporary beside the target and renamed, so a failed write leaves the old file.

alpha, color_space: None (both) writes the values as given, untagged. Given (a float image), the
image is encoded as `celray render` encodes a scene's (scenes/README.md, "Alpha, colour space and
EXR"): alpha=True takes the colour as premultiplied by the alpha channel (render(scene,
alpha=True)) and writes straight colour with alpha in PNG, premultiplied in EXR; color_space
"raw" or "srgb" (scene.color_space) says what the values are: srgb 8-bit files get the sRGB
curve, and an EXR is linear either way (raw values decoded), tagged with Rec.709 primaries.
Bad values raise celray.SettingError with the scene file's message.)");
    m.def("read_passes", &readPasses, py::arg("path"), py::arg("header") = py::none(),
          "Reads a multi-layer EXR (the passes of render_passes or `celray render --aov`) as a dict: channel name -> float32 "
          "(height, width) array, rows top-down, in file order (an EXR's channels are sorted by name). header: None or a dict, filled with its string attributes.");
    m.def("read_image", &readArray, py::arg("path"),
          "Reads an image file (any format OpenImageIO reads) as a uint8 (height, width, channels) array, rows top-down.");
}

}  // namespace celray::python
