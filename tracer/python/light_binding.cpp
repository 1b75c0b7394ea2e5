// celray.Light: the seed's one light (the scene file's "light" block, the key light), or, made with
// type=, an entry of the "lights" list (scene.lights): a point, directional or spot light with its
// colour, intensity, cone, shadows and whether it is the key light. A list entry is written as the
// entry's JSON and read by the library's own reader (readLightEntry on its own, readLightsBlock
// with the rest of the list), so its checks and messages are the scene file's.
#include <optional>
#include <string>

#include <celray/error.hpp>
#include <celray/lights.hpp>
#include <celray/material.hpp>
#include <celray/scene_file.hpp>
#include "tracer/python/light_binding.hpp"
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_keys.hpp"

namespace celray::python {

namespace {

bool isTyped(const PyLight& l) { return l.entry.size() > 0; }

// The entry's keys read by the file's entry reader; `l` changes only when they are valid.
void readEntry(PyLight& l, const py::dict& entry) {
    const std::string json = sceneJson(entry, "Light", "");
    l.light = readSetting([&] { return readLightEntry(json, "Light", ""); });
    l.entry = copied(entry);
}

void setEntryKey(PyLight& l, const char* key, const py::object& value) {
    py::dict entry = copied(l.entry);
    if (value.is_none()) {
        if (entry.contains(key)) PyDict_DelItemString(entry.ptr(), key);
    } else {
        entry[key] = value;
    }
    readEntry(l, entry);
}

[[noreturn]] void listOnly(const char* name) {
    throw SettingError(std::string("Light: ") + name +
                       ": only a light of the lights list has it (make the Light with type=\"point\", \"directional\" or \"spot\")");
}

// A light as the lights-list entry that reads back as it. The key light's entry gives its
// ambientStrength and its intensity only when it scales (the seed's light has none); a fill
// light's gives its intensity.
py::dict entryOfLight(const Light& light, bool key) {
    py::dict entry;
    entry["type"] = lightTypeName(light.type);
    if (light.positioned()) entry["position"] = fromVec3(light.position);
    if (light.aimed()) entry["direction"] = fromVec3(light.direction);
    if (!key || light.intensity != 1.0f) entry["intensity"] = light.intensity;
    if (light.type == LightType::Spot) {
        entry["innerAngle"] = light.innerAngle;
        entry["outerAngle"] = light.outerAngle;
    }
    entry["color"] = fromVec3(light.color);
    if (key) entry["ambientStrength"] = light.ambientStrength;
    if (light.shadows) entry["shadows"] = *light.shadows;
    return entry;
}

// The seed's form of a light: its lightPosition uniform, w = 0 a direction towards the light.
glm::vec4 seedPositionOf(const PyLight& l) { return l.light.seedPosition(); }

void setSeedPosition(PyLight& l, const glm::vec3& xyz, bool directional) { l.light.setSeedPosition(glm::vec4(xyz, directional ? 0.0f : 1.0f)); }

py::object entryValue(const PyLight& l, const char* key) { return l.entry.contains(key) ? py::object(l.entry[key]) : py::object(py::none()); }

PyLight typedLight(const py::dict& entry) {
    PyLight l;
    readEntry(l, entry);
    return l;
}

py::dict entryOf(const py::handle& value, std::size_t index) {
    if (py::isinstance<py::dict>(value)) return py::reinterpret_borrow<py::dict>(value);
    if (!py::isinstance<PyLight>(value))
        throw py::type_error("lights[" + std::to_string(index) + "]: expected a celray.Light or a dict of the file's keys, got " +
                             py::type::of(value).attr("__name__").cast<std::string>());
    const PyLight& l = value.cast<const PyLight&>();
    return isTyped(l) ? copied(l.entry) : entryOfLight(l.light, true);
}

std::string vecText(const glm::vec3& v) { return py::repr(fromVec3(v)).cast<std::string>(); }

py::object optionalVec(bool has, const glm::vec3& v) { return has ? py::object(fromVec3(v)) : py::object(py::none()); }

template <class T>
py::object optionalValue(const std::optional<T>& v) {
    return v ? py::cast(*v) : py::object(py::none());
}

}  // namespace

Light keyLightOf(const PyLight& light, const std::string& source) {
    if (!isTyped(light)) return light.light;
    py::list one;
    one.append(light.entry);
    Scene read;
    read.source = source;
    const std::string json = sceneJson(one, source, "lights");
    readSetting([&] { readLightsBlock(json, read); });
    return read.keyLight();
}

py::list lightsOf(const Scene& scene) {
    py::list lights;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) lights.append(py::cast(typedLight(entryOfLight(scene.lights[i], i == 0))));
    return lights;
}

void setLights(Scene& scene, const py::object& value) {
    if (value.is_none()) {
        scene.lights.resize(1);
        return;
    }
    if (!py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value))
        throw py::type_error(echoed(scene.source) + ": lights: expected a list of celray.Light (or None: the key light alone), got " +
                             py::type::of(value).attr("__name__").cast<std::string>());
    py::list entries;
    std::size_t index = 0;
    for (const py::handle item : value) entries.append(entryOf(item, index++));
    const std::string json = sceneJson(entries, scene.source, "lights");
    readSetting([&] { readLightsBlock(json, scene); });
}

void bindLight(py::module_& m) {
    py::class_<PyLight> light(m, "Light", R"(A light: the seed's one light (scene.light, the scene file's "light" block), or, with type=,
one light of a list (scene.lights, the file's "lights" entries).

Light(position=(3, 4, 5), directional=False, color=(1, 1, 1), ambient_strength=0.1)
    the seed's lightPosition, lightColor and ambientStrength uniforms; directional=True makes
    position a direction towards the light (w = 0) instead of a point.
Light(type="point" | "directional" | "spot", position=None, direction=None, color=None,
      intensity=None, inner_angle=None, outer_angle=None, ambient_strength=None, key=None, shadows=None)
    a list entry, with the file's keys in snake_case and its defaults for what is None; checked
    by the file's reader (celray.SettingError with its message). direction is the way the light
    travels. key=True makes it the key light, the one that drives the toon bands (default: the
    first that does not say False); shadows: this light's own shadow rays (default: scene.shadows).)");
    light.def(py::init([](const py::object& position, const py::object& directional, const py::object& color, const py::object& ambient,
                          const py::object& type, const py::object& direction, const py::object& intensity, const py::object& inner,
                          const py::object& outer, const py::object& key, const py::object& shadows) {
                  PyLight l;
                  if (type.is_none()) {
                      if (!direction.is_none()) listOnly("direction");
                      if (!intensity.is_none()) listOnly("intensity");
                      if (!inner.is_none()) listOnly("inner_angle");
                      if (!outer.is_none()) listOnly("outer_angle");
                      if (!key.is_none()) listOnly("key");
                      const glm::vec3 xyz = position.is_none() ? glm::vec3(seedPositionOf(l)) : toVec3(position, "Light: position");
                      setSeedPosition(l, xyz, !directional.is_none() && directional.cast<bool>());
                      if (!color.is_none()) l.light.color = toVec3(color, "Light: color");
                      if (!ambient.is_none()) l.light.ambientStrength = ambient.cast<float>();
                      if (!shadows.is_none()) l.light.shadows = shadows.cast<bool>();
                      return l;
                  }
                  if (!directional.is_none())
                      throw SettingError("Light: directional: a light of the lights list says type=\"directional\" instead");
                  readEntry(l, givenKeys({{"type", type},
                                          {"position", position},
                                          {"direction", direction},
                                          {"color", color},
                                          {"intensity", intensity},
                                          {"innerAngle", inner},
                                          {"outerAngle", outer},
                                          {"ambientStrength", ambient},
                                          {"key", key},
                                          {"shadows", shadows}}));
                  return l;
              }),
              py::arg("position") = py::none(), py::arg("directional") = py::none(), py::arg("color") = py::none(),
              py::arg("ambient_strength") = py::none(), py::arg("type") = py::none(), py::arg("direction") = py::none(),
              py::arg("intensity") = py::none(), py::arg("inner_angle") = py::none(), py::arg("outer_angle") = py::none(),
              py::arg("key") = py::none(), py::arg("shadows") = py::none(),
              "The seed's light without type (color and ambient_strength are its declared uniforms: only the general toon "
              "model reads color), a list entry with it.");
    light.def_property_readonly(
        "type", [](const PyLight& l) { return isTyped(l) ? py::object(py::str(lightTypeName(l.light.type))) : py::object(py::none()); },
        "\"point\", \"directional\" or \"spot\" for a list entry; None for the seed's light.");
    light.def_property(
        "position",
        [](const PyLight& l) {
            if (!isTyped(l)) return py::object(fromVec3(glm::vec3(seedPositionOf(l))));
            return optionalVec(l.light.type != LightType::Directional, l.light.position);
        },
        [](PyLight& l, const py::object& v) {
            if (isTyped(l)) return setEntryKey(l, "position", v);
            setSeedPosition(l, toVec3(v, "Light: position"), seedPositionOf(l).w == 0.0f);
        },
        "A point (world space) or, for the seed's directional light, a direction towards it (3 floats); None for a directional entry.");
    light.def_property(
        "directional", [](const PyLight& l) { return isTyped(l) ? l.light.type == LightType::Directional : seedPositionOf(l).w == 0.0f; },
        [](PyLight& l, bool directional) {
            if (isTyped(l)) throw SettingError("Light: directional: a light of the lights list says type=\"directional\" instead");
            setSeedPosition(l, glm::vec3(seedPositionOf(l)), directional);
        },
        "True: a directional light (the seed's: position is a direction, w = 0).");
    light.def_property(
        "direction", [](const PyLight& l) { return optionalVec(isTyped(l) && l.light.type != LightType::Point, l.light.direction); },
        [](PyLight& l, const py::object& v) {
            if (!isTyped(l)) listOnly("direction");
            setEntryKey(l, "direction", v);
        },
        "The way a directional or spot light travels, world space (3 floats); None otherwise.");
    light.def_property(
        "color", [](const PyLight& l) { return fromVec3(l.light.color); },
        [](PyLight& l, const py::object& v) {
            if (isTyped(l)) return setEntryKey(l, "color", v);
            l.light.color = toVec3(v, "Light: color");
        },
        "The light's colour (3 floats): the seed's lightColor, read by the general toon model and by fill lights.");
    light.def_property(
        "intensity", [](const PyLight& l) { return l.light.intensity; },
        [](PyLight& l, const py::object& v) {
            if (!isTyped(l)) listOnly("intensity");
            setEntryKey(l, "intensity", v);
        },
        "Scales the colour (0 or more; the key light's is 1).");
    light.def_property(
        "inner_angle",
        [](const PyLight& l) {
            return isTyped(l) && l.light.type == LightType::Spot ? py::object(py::float_(l.light.innerAngle)) : py::object(py::none());
        },
        [](PyLight& l, const py::object& v) {
            if (!isTyped(l)) listOnly("inner_angle");
            setEntryKey(l, "innerAngle", v);
        },
        "A spot's full-light cone, degrees from its axis; None for other lights.");
    light.def_property(
        "outer_angle",
        [](const PyLight& l) {
            return isTyped(l) && l.light.type == LightType::Spot ? py::object(py::float_(l.light.outerAngle)) : py::object(py::none());
        },
        [](PyLight& l, const py::object& v) {
            if (!isTyped(l)) listOnly("outer_angle");
            setEntryKey(l, "outerAngle", v);
        },
        "A spot's cone, degrees from its axis: no light outside it; None for other lights.");
    light.def_property(
        "ambient_strength",
        [](const PyLight& l) { return isTyped(l) ? entryValue(l, "ambientStrength") : py::object(py::float_(l.light.ambientStrength)); },
        [](PyLight& l, const py::object& v) {
            if (isTyped(l)) return setEntryKey(l, "ambientStrength", v);
            l.light.ambientStrength = v.cast<float>();
        },
        "The seed's ambientStrength (the key light's only; None on an entry that does not give it).");
    light.def_property(
        "key", [](const PyLight& l) { return isTyped(l) ? entryValue(l, "key") : py::object(py::none()); },
        [](PyLight& l, const py::object& v) {
            if (!isTyped(l)) listOnly("key");
            setEntryKey(l, "key", v);
        },
        "True: the key light of its list; False: never; None: the first entry not saying False is.");
    light.def_property(
        "shadows", [](const PyLight& l) { return optionalValue(l.light.shadows); },
        [](PyLight& l, const py::object& v) {
            if (isTyped(l)) return setEntryKey(l, "shadows", v);
            l.light.shadows = v.is_none() ? std::nullopt : std::optional<bool>(v.cast<bool>());
        },
        "Whether this light's shadow rays are traced; None: the scene's shadows.");
    light.def("scene_keys", [](const PyLight& l) { return isTyped(l) ? copied(l.entry) : entryOfLight(l.light, true); },
              "The light as an entry of the scene file's \"lights\" list (a dict of its keys).");
    light.def("__repr__", [](const PyLight& l) {
        if (!isTyped(l))
            return "celray.Light(position=" + vecText(glm::vec3(seedPositionOf(l))) + ", directional=" +
                   (seedPositionOf(l).w == 0.0f ? "True" : "False") + ", color=" + vecText(l.light.color) +
                   ", ambient_strength=" + py::repr(py::float_(l.light.ambientStrength)).cast<std::string>() + ")";
        std::string text = "celray.Light(";
        bool first = true;
        for (const auto& item : l.entry) {
            text += (first ? "" : ", ") + item.first.cast<std::string>() + "=" + py::repr(item.second).cast<std::string>();
            first = false;
        }
        return text + ")";
    });
}

}  // namespace celray::python
