#include "tracer/python/image_settings.hpp"

#include <pybind11/stl.h>

#include <celray/image_output.hpp>
#include <celray/scene_file.hpp>
#include "tracer/python/scene_keys.hpp"

namespace celray::python {

void readImageKeys(ImageSettings& image, const std::string& source, const py::dict& keys) {
    py::dict given;
    for (const auto& item : keys) {
        if (item.second.is_none()) continue;
        // Python's empty selection is every pass, as scene.aovs reports it (so `scene.aovs =
        // scene.aovs` holds); the scene file refuses "aovs": [], the reader is not asked.
        if (item.first.cast<std::string>() == "aovs" && py::isinstance<py::sequence>(item.second) &&
            !py::isinstance<py::str>(item.second) && py::len(item.second) == 0) {
            image.aovs.clear();
            continue;
        }
        given[item.first] = item.second;
    }
    if (given.size() == 0) return;
    const std::string json = sceneJson(given, source, "image");
    readSetting([&] { readImageOutputBlock(json, image, source, "image"); });
}

py::object filterBlock(const py::object& value) {
    py::dict block;
    if (value.is_none()) {
        block["type"] = "box";
        return std::move(block);
    }
    if (py::isinstance<py::str>(value)) {
        const std::string text = value.cast<std::string>();
        const std::size_t colon = text.find(':');
        block["type"] = text.substr(0, colon);
        if (colon == std::string::npos) return std::move(block);
        // A width that is not a number stays text, so the reader says so ("expected a number").
        const py::str width(text.substr(colon + 1));
        try {
            block["width"] = py::float_(width);
        } catch (const py::error_already_set&) {
            block["width"] = width;
        }
        return std::move(block);
    }
    if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
        const py::sequence pair = py::reinterpret_borrow<py::sequence>(value);
        if (pair.size() != 2) throw py::type_error("filter: expected (type, width), got " + py::repr(value).cast<std::string>().substr(0, 80));
        block["type"] = pair[0];
        block["width"] = pair[1];
        return std::move(block);
    }
    return value;  // a dict (or anything else, which the reader names)
}

// One key of the scene's image block, read by the scene file's reader.
static void setImageKey(PyScene& s, const char* key, const py::object& value) {
    py::dict keys;
    keys[key] = value;
    readImageKeys(s.scene.image, s.scene.source, keys);
}

void bindImageOutput(SceneClass& scene) {
    scene.def_property(
        "alpha", [](const PyScene& s) { return s.scene.image.alpha; },
        [](PyScene& s, const py::object& on) { setImageKey(s, "alpha", on); },
        "True: coverage alpha over a transparent background (the colour premultiplied, background not composited); "
        "write_image(..., alpha=True) then writes straight alpha in PNG, premultiplied in EXR (image.alpha).");
    scene.def_property(
        "color_space", [](const PyScene& s) { return std::string(colorSpaceName(s.scene.image.colorSpace)); },
        [](PyScene& s, const py::object& name) { setImageKey(s, "colorSpace", name); },
        "\"raw\" (values written as computed) or \"srgb\" (they are linear light; 8-bit files get the sRGB curve): "
        "what write_image(..., color_space=scene.color_space) encodes; the render is the same (image.colorSpace).");
    scene.def_property(
        "filter", [](const PyScene& s) { return py::make_tuple(filterTypeName(s.scene.image.filter.type), s.scene.image.filter.width); },
        [](PyScene& s, const py::object& value) { setImageKey(s, "filter", filterBlock(value)); },
        "The reconstruction filter of the samples as (type, width): \"box\" (width 1: each pixel's own samples), "
        "\"gaussian\" or \"blackman-harris\" (default width 3), width 1 to 16 pixels. Set it to a name, \"type:width\", "
        "(type, width) or None (the box) (image.filter).");
    scene.def_property(
        "aovs", [](const PyScene& s) { return s.scene.image.aovs; },
        [](PyScene& s, const py::object& names) { setImageKey(s, "aovs", names.is_none() ? py::object(py::list()) : names); },
        "The render passes render_passes makes beside R G B A, by name (Z, N, intensity, band, line, shadow, objectId, "
        "materialId, CryptoObject, CryptoMaterial, reflection); empty or None: all of them (image.aovs).");
}

}  // namespace celray::python
