// celray.Scene and celray.load_scene. A Scene is plain data, as in C++: image settings, camera,
// light, toon model, lines and objects. Settings are checked when they are assigned (the message
// starts with the scene's source, as the scene file's would), and the whole scene again by render.
#include <filesystem>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <celray/lights.hpp>

#include <celray/error.hpp>
#include <celray/framing.hpp>
#include <celray/animation.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/python/bindings.hpp"
#include "tracer/python/image_settings.hpp"
#include "tracer/python/light_binding.hpp"
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_binding.hpp"
#include "tracer/python/scene_keys.hpp"
#include "tracer/python/scene_settings.hpp"

namespace celray::python {

namespace {

std::shared_ptr<PyScene> loadScene(const std::filesystem::path& path, const py::object& width, const py::object& height,
                                   bool flipNormals, bool recomputeNormals, const std::string& animation) {
    SceneLoadOptions options;
    options.animationName = animation;
    options.flipNormals = flipNormals;
    options.recomputeNormals = recomputeNormals;
    if (width.is_none() != height.is_none()) throw Error(echoed(path.string()) + ": give both width and height, or neither");
    if (!width.is_none()) {
        options.width = width.cast<int>();
        options.height = height.cast<int>();
        if (options.width <= 0 || options.height <= 0)
            throw Error(echoed(path.string()) + ": width and height must be positive, got " + std::to_string(options.width) + "x" +
                        std::to_string(options.height));
    }
    LoadedScene loaded;
    {
        // Meshes of millions of triangles take a while to read: other Python threads run meanwhile.
        py::gil_scoped_release release;
        loaded = loadSceneFile(path.string(), options);
    }
    warnLines(loaded.warnings);
    auto result = std::make_shared<PyScene>();
    result->scene = std::move(loaded.scene);
    for (const SceneObject& object : result->scene.objects) result->names.push_back(object.mesh ? object.mesh->source : std::string());
    // As `celray render` shows a still of an animated file: at frame 1, time 0.
    result->animation = loaded.animation;
    if (result->animation) poseSceneAt(*result->animation, 0.0, result->scene);
    return result;
}

// frame(view=...) by the names --view takes (viewName), in the order a message lists them.
View viewNamed(const std::string& name, const std::string& source) {
    std::string known;
    for (const View view : {View::Front, View::Back, View::Left, View::Right, View::Top, View::ThreeQuarter}) {
        if (name == viewName(view)) return view;
        known += (known.empty() ? "" : ", ") + std::string(viewName(view));
    }
    throw Error(echoed(source) + ": view '" + echoed(name) + "': expected " + known);
}

void setSize(PyScene& s, int width, int height) {
    ImageSettings image = s.scene.image;
    image.width = width;
    image.height = height;
    validateImageSettings(image, s.scene.source);
    s.scene.image = image;
}

py::object linesOf(const PyScene& s) { return s.scene.lines.enabled ? py::cast(s.scene.lines) : py::none(); }

void setLines(PyScene& s, const py::object& value) {
    if (value.is_none() || (py::isinstance<py::bool_>(value) && !value.cast<bool>())) {
        s.scene.lines.enabled = false;
        return;
    }
    LineStyle style;
    if (!py::isinstance<py::bool_>(value)) style = assignedValue<LineStyle>(value, "Scene.lines", "a celray.LineStyle, True, False or None");
    style.enabled = true;
    validateLineStyle(style, s.scene.source, "lines");
    s.scene.lines = style;
}

}  // namespace

void bindScene(py::module_& m) {
    SceneClass scene(m, "Scene", R"(A scene: image settings, camera, light, toon model, feature lines and objects.

Scene(width=640, height=480, name="scene") is an empty scene to build in code (add_object); the
name starts its error messages. celray.load_scene(path) reads a scene file or a bare mesh file.
Render it with celray.render(scene).)");
    scene.def(py::init([](int width, int height, const std::string& name) {
                  auto s = std::make_shared<PyScene>();
                  s->scene.source = name;
                  setSize(*s, width, height);
                  return s;
              }),
              py::arg("width") = 640, py::arg("height") = 480, py::arg("name") = "scene");
    scene.def_property_readonly("source", [](const PyScene& s) { return s.scene.source; },
                                "The scene or mesh file it was loaded from, or the name it was given: the start of its messages.");
    scene.def_property(
        "width", [](const PyScene& s) { return s.scene.image.width; }, [](PyScene& s, const py::object& w) { setSize(s, assignedValue<int>(w, "Scene.width", "an int"), s.scene.image.height); },
        "Image width in pixels (1 to 32768).");
    scene.def_property(
        "height", [](const PyScene& s) { return s.scene.image.height; }, [](PyScene& s, const py::object& h) { setSize(s, s.scene.image.width, assignedValue<int>(h, "Scene.height", "an int")); },
        "Image height in pixels (1 to 32768).");
    scene.def_property(
        "samples", [](const PyScene& s) { return s.scene.image.samples; },
        [](PyScene& s, const py::object& value) {
            const int n = assignedValue<int>(value, "Scene.samples", "an int");
            if (n < 1 || n > kMaxSamples)
                throw Error(echoed(s.scene.source) + ": image: samples must be in 1.." + std::to_string(kMaxSamples) + ", got " +
                            std::to_string(n));
            s.scene.image.samples = n;
        },
        "Anti-aliasing: samples x samples stratified rays per pixel, 1 to 16 (1: one ray through the pixel centre).");
    scene.def_property(
        "background", [](const PyScene& s) { return fromVec3(s.scene.image.background); },
        [](PyScene& s, const py::object& v) { s.scene.image.background = toVec3(v, echoed(s.scene.source) + ": image: background"); },
        "Linear RGB where nothing is hit (3 floats).");
    scene.def_property(
        "shadows", [](const PyScene& s) { return s.scene.shadows; }, [](PyScene& s, const py::object& on) { s.scene.shadows = assignedValue<bool>(on, "Scene.shadows", "True or False"); },
        "True traces shadow rays: a point that cannot see the light falls to the lowest band.");
    scene.def_property(
        "toon_preset", [](const PyScene& s) { return s.scene.toon.name; },
        [](PyScene& s, const py::object& name) {
            s.scene.toon = presetNamed(assignedValue<std::string>(name, "Scene.toon_preset", "a preset name (str)"), echoed(s.scene.source) + ": toon");
        },
        "The toon preset's name (\"seed\", \"point\"; celray.presets()); setting it resets the toon numbers to the preset's.");
    scene.def_property(
        "toon", [](const PyScene& s) { return s.scene.toon; }, [](PyScene& s, const py::object& t) { s.scene.toon = assignedValue<ToonPreset>(t, "Scene.toon", "a celray.Toon"); },
        "The toon look as a celray.Toon, the scene file's toon block: a preset, its numbers and the general toon model "
        "(a copy: assign it back after changing it).");
    scene.def_property(
        "camera", [](const PyScene& s) { return s.scene.camera; },
        [](PyScene& s, const py::object& value) {
            const Camera c = assignedValue<Camera>(value, "Scene.camera", "a celray.Camera");
            validateCamera(c, s.scene.source);
            s.scene.camera = c;
        },
        "The celray.Camera (a copy: assign it back after changing it).");
    scene.def_property(
        "light", [](const PyScene& s) { return PyLight{s.scene.keyLight(), py::dict()}; },
        [](PyScene& s, const py::object& l) {
            const Light key = keyLightOf(assignedValue<PyLight>(l, "Scene.light", "a celray.Light"), s.scene.source);
            readSetting([&] { validateLight(key, s.scene.source, "lights[0]"); });  // the seed's form is not read by the file's reader
            s.scene.keyLight() = key;
        },
        "The key light, the one that drives the toon bands, as the seed's celray.Light (a copy: assign it back after "
        "changing it). A list entry (Light(type=...)) is taken as the key of a one-light list. The fill lights stay.");
    scene.def_property(
        "lights", [](const PyScene& s) { return lightsOf(s.scene); }, [](PyScene& s, const py::object& v) { setLights(s.scene, v); },
                       "Every light, the key light first, as list entries (celray.Light with a type): the scene file's "
                       "\"lights\". Setting a list (celray.Light or dicts of the file's keys) reads it as the file's list "
                       "(which is the key, the others fill lights; celray.SettingError with the file's message); None "
                       "keeps the key light alone.");
    scene.def_property("lines", &linesOf, &setLines,
                       "The scene's feature-line style (celray.LineStyle), the default of every object without its own; "
                       "None draws no lines, True the default style.");
    scene.def(
        "frame",
        [](PyScene& s, const std::string& view, const py::object& up) {
            FramingOptions options;
            options.view = viewNamed(view, s.scene.source);
            options.up = toVec3(up, echoed(s.scene.source) + ": frame: up");
            if (s.scene.objects.empty()) throw Error(echoed(s.scene.source) + ": the scene has no objects to frame");
            frameScene(s.scene, options);
        },
        py::arg("view") = "three-quarter", py::arg("up") = py::make_tuple(0.0, 1.0, 0.0),
        "Points the camera at every object from one side of their principal axes, filling 85 % of the frame "
        "(the bare-mesh rule of scenes/README.md): view is front, back, left, right, top or three-quarter; up the model's up.");
    scene.def("__repr__", [](const PyScene& s) {
        return "<celray.Scene " + py::repr(py::str(s.scene.source)).cast<std::string>() + " " + std::to_string(s.scene.image.width) + "x" +
               std::to_string(s.scene.image.height) + ", " + std::to_string(s.scene.objects.size()) + " objects>";
    });
    bindImageOutput(scene);
    bindObjects(m, scene);
    bindAnimation(scene);

    m.def("load_scene", &loadScene, py::arg("path"), py::arg("width") = py::none(), py::arg("height") = py::none(),
          py::arg("flip_normals") = false, py::arg("recompute_normals") = false, py::arg("animation") = "",
          R"(Reads a JSON scene file (scenes/README.md) or a bare mesh file (.obj .ply .off .stl ...), framed
as `celray render` frames it. width and height (both or neither) replace the scene's image size.
A glTF animation (animation: its name, default the file's first, as --animation) is posed at time
0; Scene.pose_frame(K) moves it to frame K, as `celray render --frame K` shows it.
Mesh warnings are issued as celray.Warning; anything wrong raises celray.Error with celray's
one-line message ("<file>: <what is wrong>").)");
}

}  // namespace celray::python
