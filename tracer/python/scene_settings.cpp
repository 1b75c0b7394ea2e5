// The scene's settings as Python classes: Camera, Material and Texture here, Light
// (light_binding.cpp), LineStyle (line_style_binding.cpp) and Toon with its blocks (toon_binding.cpp).
// Each wraps the public C++ struct itself (no copy of its fields), so what Python sets is exactly
// what the C++ API and a scene file would set; keyword names are the scene file's keys in
// snake_case, without the seed's "Color" suffixes on materials.
#include <cmath>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <celray/camera.hpp>
#include <celray/error.hpp>
#include <celray/lines.hpp>
#include <celray/scene_validation.hpp>
#include <celray/material.hpp>
#include <celray/toon_preset.hpp>
#include <celray/turntable.hpp>
#include "tracer/python/bindings.hpp"
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_settings.hpp"

namespace celray::python {

namespace {

std::string vecText(const glm::vec3& v) {
    return "(" + py::repr(py::float_(v.x)).cast<std::string>() + ", " + py::repr(py::float_(v.y)).cast<std::string>() + ", " +
           py::repr(py::float_(v.z)).cast<std::string>() + ")";
}

void refuseOnMatrices(const Camera& camera, const char* field) {
    if (camera.explicitMatrices)
        throw Error(std::string("Camera: ") + field + ": this camera was made from matrices, which it keeps; make a new Camera(...) instead");
}

// A vec3 property checked on assignment: `what` names it in the message ("Camera: eye").
template <typename T>
void vec3Property(py::class_<T>& cls, const char* name, glm::vec3 T::*field, const char* what, const char* doc,
                  void (*guard)(const T&, const char*) = nullptr) {
    cls.def_property(
        name, [field](const T& self) { return fromVec3(self.*field); },
        [field, what, guard, name](T& self, const py::object& value) {
            if (guard) guard(self, name);
            self.*field = toVec3(value, what);
        },
        doc);
}

const char* wrapName(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat: return "repeat";
        case TextureWrap::Clamp: return "clamp";
        case TextureWrap::Mirror: return "mirror";
    }
    return "repeat";
}

TextureWrap parseWrap(const std::string& name, const char* what) {
    if (name == "repeat") return TextureWrap::Repeat;
    if (name == "clamp") return TextureWrap::Clamp;
    if (name == "mirror") return TextureWrap::Mirror;
    throw Error(std::string("Texture: ") + what + ": unknown wrap mode '" + echoed(name) + "' (repeat, clamp, mirror)");
}

void bindCamera(py::module_& m) {
    py::class_<Camera> camera(m, "Camera", R"(The camera: exactly glm::lookAt(eye, target, up) and glm::perspective(fovy, width / height,
near, far), the matrices the raster version uploads (the scene file's "camera" block).

Camera(eye=(0, 1, 4), target=(0, 0, 0), up=(0, 1, 0), fovy=45, near=0.1, far=100)
Camera(..., type="orthographic", size=4)   glm::ortho over a view 4 units high (the file's type, size)
Camera.from_matrices(view, projection) takes a host program's own 4x4 matrices instead.)");
    camera.def(py::init([](const py::object& eye, const py::object& target, const py::object& up, float fovy, float near, float far,
                          const std::string& type, float size) {
                   Camera c;
                   if (type == "orthographic") c.type = CameraType::Orthographic;
                   else if (type != "perspective")
                       throw py::value_error("Camera: type '" + echoed(type) + "': expected 'perspective' or 'orthographic'");
                   c.size = size;
                   c.eye = toVec3(eye, "Camera: eye");
                   c.target = toVec3(target, "Camera: target");
                   c.up = toVec3(up, "Camera: up");
                   c.fovy = fovy;
                   c.near = near;
                   c.far = far;
                   validateCamera(c, "Camera");
                   return c;
               }),
               py::arg("eye") = py::make_tuple(0.0, 1.0, 4.0), py::arg("target") = py::make_tuple(0.0, 0.0, 0.0),
               py::arg("up") = py::make_tuple(0.0, 1.0, 0.0), py::arg("fovy") = 45.0f, py::arg("near") = 0.1f, py::arg("far") = 100.0f,
               py::kw_only(), py::arg("type") = "perspective", py::arg("size") = 2.0f,
               "A look-at camera: world-space eye, target and up; fovy the vertical field of view in degrees, in (0, 180); "
               "0 < near < far; type 'orthographic' with size, the view's height in world units (> 0), replaces fovy. Raises celray.Error for eye = target, up along the view and the like.");
    camera.def_static(
        "from_matrices",
        [](const py::object& view, const py::object& projection) {
            Camera c = Camera::fromMatrices(toMat4(view, "Camera.from_matrices: view"), toMat4(projection, "Camera.from_matrices: projection"));
            validateCamera(c, "Camera.from_matrices");
            return c;
        },
        py::arg("view"), py::arg("projection"),
        R"(A camera from a host's own (4, 4) view and projection matrices, in the column-vector convention
(clip = projection @ view @ world, as NumPy and Blender write them). The projection is used as
given, whatever the image's aspect; near and far are read from it.)");
    auto guard = [](const Camera& c, const char* field) { refuseOnMatrices(c, field); };
    vec3Property<Camera>(camera, "eye", &Camera::eye, "Camera: eye", "The eye, world space (3 floats).", guard);
    vec3Property<Camera>(camera, "target", &Camera::target, "Camera: target", "The point looked at, world space (3 floats).", guard);
    vec3Property<Camera>(camera, "up", &Camera::up, "Camera: up", "The up direction, world space (3 floats).", guard);
    camera.def_property(
        "fovy", [](const Camera& c) { return c.fovy; },
        [](Camera& c, float v) {
            refuseOnMatrices(c, "fovy");
            c.fovy = v;
        },
        "Vertical field of view in degrees.");
    camera.def_property(
        "near", [](const Camera& c) { return c.near; },
        [](Camera& c, float v) {
            refuseOnMatrices(c, "near");
            c.near = v;
        },
        "Near clip plane distance.");
    camera.def_property(
        "far", [](const Camera& c) { return c.far; },
        [](Camera& c, float v) {
            refuseOnMatrices(c, "far");
            c.far = v;
        },
        "Far clip plane distance.");
    camera.def_property_readonly("type", [](const Camera& c) { return c.parallel() ? "orthographic" : "perspective"; },
                                 "'perspective' or 'orthographic' (a camera from matrices: its projection decides).");
    camera.def_property_readonly("size", [](const Camera& c) { return c.size; }, "An orthographic camera's view height, world units.");
    camera.def_property_readonly("from_host_matrices", [](const Camera& c) { return c.explicitMatrices; },
                                 "True for a camera made by from_matrices (eye, target and up are then read from its view matrix).");
    camera.def("view", [](const Camera& c) { return fromMat4(c.view()); }, "The (4, 4) view matrix (column-vector convention).");
    camera.def("projection", [](const Camera& c, int width, int height) { return fromMat4(c.projection(width, height)); },
               py::arg("width"), py::arg("height"), "The (4, 4) projection matrix for an image of this size.");
    camera.def("turntable", [](const Camera& c, int frame, int frames) {
                   if (frames < 1 || frames > kMaxTurntableFrames)
                       throw Error("Camera.turntable: frames must be 1 to " + std::to_string(kMaxTurntableFrames) + ", got " + std::to_string(frames));
                   return turntableCamera(c, frame, frames);
               },
               py::arg("frame"), py::arg("frames"),
               "The camera of frame `frame` (1-based) of a turntable of `frames` frames a revolution: the eye turned about the "
               "target's up axis by 360 * (frame - 1) / frames degrees; frame 1 is this camera. The command line's --turntable "
               "and the scene file's camera.turntable, the same camera bit for bit.");
    camera.def("__repr__", [](const Camera& c) {
        if (c.explicitMatrices) return std::string("celray.Camera.from_matrices(...)");
        return "celray.Camera(eye=" + vecText(c.eye) + ", target=" + vecText(c.target) + ", up=" + vecText(c.up) +
               ", fovy=" + py::repr(py::float_(c.fovy)).cast<std::string>() + ", near=" + py::repr(py::float_(c.near)).cast<std::string>() +
               ", far=" + py::repr(py::float_(c.far)).cast<std::string>() +
               (c.type == CameraType::Orthographic ? ", type='orthographic', size=" + py::repr(py::float_(c.size)).cast<std::string>() : std::string()) + ")";
    });
}

void setMaterialLines(Material& mat, const py::object& value) {
    if (value.is_none()) {
        mat.lines.reset();
    } else if (py::isinstance<py::bool_>(value)) {
        LineStyle style;  // True: the default style, drawn; False: none of its lines
        style.enabled = value.cast<bool>();
        mat.lines = style;
    } else {
        if (!py::isinstance<LineStyle>(value)) throw Error("Material: lines: expected a celray.LineStyle, True, False or None");
        const LineStyle style = value.cast<LineStyle>();
        validateLineStyle(style, "Material", "lines");
        mat.lines = style;
    }
}

void setMaterialToon(Material& mat, const py::object& value) {
    if (value.is_none()) return mat.toon.reset();
    if (!py::isinstance<ToonPreset>(value)) throw Error("Material: toon: expected a celray.Toon or None");
    const ToonPreset toon = value.cast<ToonPreset>();
    if (!toon.model) throw Error("Material: toon: the celray.Toon has no general toon model (use cel, soft, or give bands)");
    validateToonModel(*toon.model, "Material", "toon");
    mat.toon = *toon.model;
}

void bindMaterial(py::module_& m) {
    py::class_<TextureRef> texture(m, "Texture", R"(An image file whose colour multiplies a material's diffuse colour where the mesh has UVs.

Texture(path, wrap_s="repeat", wrap_t="repeat"); wrap modes "repeat", "clamp", "mirror".)");
    texture.def(py::init([](const std::string& path, const std::string& wrapS, const std::string& wrapT) {
                    if (path.empty()) throw Error("Texture: path: empty");
                    TextureRef t;
                    t.path = path;
                    t.wrapS = parseWrap(wrapS, "wrap_s");
                    t.wrapT = parseWrap(wrapT, "wrap_t");
                    return t;
                }),
                py::arg("path"), py::arg("wrap_s") = "repeat", py::arg("wrap_t") = "repeat");
    texture.def_readonly("path", &TextureRef::path, "The image file.");
    texture.def_property_readonly("wrap_s", [](const TextureRef& t) { return wrapName(t.wrapS); }, "Wrap mode across u.");
    texture.def_property_readonly("wrap_t", [](const TextureRef& t) { return wrapName(t.wrapT); }, "Wrap mode across v.");
    texture.def("__repr__", [](const TextureRef& t) {
        return "celray.Texture(" + py::repr(py::str(t.path)).cast<std::string>() + ", wrap_s='" + wrapName(t.wrapS) + "', wrap_t='" +
               wrapName(t.wrapT) + "')";
    });

    py::class_<Material> material(m, "Material", R"(A material: the seed's uniforms (the scene file's "material" block).

Material(diffuse=(0.8, 0.3, 0.2), ambient=(0.1, 0.05, 0.05), specular=(1, 1, 1), emission=(0, 0, 0),
         shininess=2.5, opacity=1.0, texture=None, lines=None, toon=None)
The toon shading reads ambient, diffuse and shininess (the highlight band is shininess * 0.3);
specular and emission are the seed's declared uniforms, kept but unused; opacity (0 to 1) is blended
over what lies behind, in depth order, by both back ends. texture: None,
a path, or a celray.Texture. lines: None (the object's), False (none) or a celray.LineStyle: the
line style of this material's triangles; toon: None (the object's) or a celray.Toon whose general
model (cel, soft, or bands given) shades them (scenes/README.md, "Styles per object and per material").)");
    material.def(py::init([](const py::object& diffuse, const py::object& ambient, const py::object& specular, const py::object& emission,
                             float shininess, float opacity, const py::object& textureValue, const py::object& lines,
                             const py::object& toon) {
                     Material mat;
                     mat.diffuseColor = toVec3(diffuse, "Material: diffuse");
                     mat.ambientColor = toVec3(ambient, "Material: ambient");
                     mat.specularColor = toVec3(specular, "Material: specular");
                     mat.emissionColor = toVec3(emission, "Material: emission");
                     mat.shininess = shininess;
                     mat.opacity = opacity;
                     mat.diffuseTexture = toTexture(textureValue);
                     setMaterialLines(mat, lines);
                     setMaterialToon(mat, toon);
                     return mat;
                 }),
                 py::arg("diffuse") = py::make_tuple(0.8, 0.3, 0.2), py::arg("ambient") = py::make_tuple(0.1, 0.05, 0.05),
                 py::arg("specular") = py::make_tuple(1.0, 1.0, 1.0), py::arg("emission") = py::make_tuple(0.0, 0.0, 0.0),
                 py::arg("shininess") = 2.5f, py::arg("opacity") = 1.0f, py::arg("texture") = py::none(), py::arg("lines") = py::none(),
                 py::arg("toon") = py::none());
    material.def_property(
        "lines", [](const Material& mat) { return mat.lines ? py::cast(*mat.lines) : py::none(); }, &setMaterialLines,
        "None (the object's style), or this material's celray.LineStyle (False sets one that draws nothing).");
    material.def_property(
        "toon",
        [](const Material& mat) {
            if (!mat.toon) return py::object(py::none());
            ToonPreset t = presetByName("cel");  // a Toon holding the model (its preset's own keys are the scene's)
            t.model = *mat.toon;
            return py::cast(t);
        },
        &setMaterialToon, "None (the object's model), or a celray.Toon whose general toon model shades this material.");
    vec3Property<Material>(material, "diffuse", &Material::diffuseColor, "Material: diffuse", "The seed's diffuseColor (3 floats).");
    vec3Property<Material>(material, "ambient", &Material::ambientColor, "Material: ambient", "The seed's ambientColor (3 floats).");
    vec3Property<Material>(material, "specular", &Material::specularColor, "Material: specular", "The seed's specularColor (unused).");
    vec3Property<Material>(material, "emission", &Material::emissionColor, "Material: emission", "The seed's emissionColor (unused).");
    material.def_readwrite("shininess", &Material::shininess, "Multiplies the colour in the highlight band.");
    material.def_readwrite("opacity", &Material::opacity, "The share of the light the surface stops (1 opaque; below 1 blended in depth order).");
    material.def_property(
        "texture", [](const Material& mat) { return mat.diffuseTexture.empty() ? py::none() : py::cast(mat.diffuseTexture); },
        [](Material& mat, const py::object& t) { mat.diffuseTexture = toTexture(t); }, "None or a celray.Texture (a path is accepted too).");
    material.def("__repr__", [](const Material& mat) {
        return "celray.Material(diffuse=" + vecText(mat.diffuseColor) + ", ambient=" + vecText(mat.ambientColor) +
               ", shininess=" + py::repr(py::float_(mat.shininess)).cast<std::string>() + ")";
    });
}

}  // namespace

TextureRef toTexture(const py::object& value) {
    if (value.is_none()) return {};
    if (py::isinstance<TextureRef>(value)) return value.cast<TextureRef>();
    const py::object os = py::module_::import("os");
    if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
        TextureRef t;
        t.path = os.attr("fspath")(value).cast<std::string>();
        if (t.path.empty()) throw Error("Material: texture: empty path");
        return t;
    }
    throw Error("Material: texture: expected None, a path or a celray.Texture");
}

ToonPreset presetNamed(const std::string& name, const std::string& what) {
    try {
        return presetByName(name);
    } catch (const Error& e) {
        throw Error(what + ": " + e.what());
    }
}

void bindSettings(py::module_& m) {
    bindCamera(m);
    bindLight(m);
    bindLineStyle(m);
    bindMaterial(m);
    bindToon(m);
    bindSchema(m);
}

}  // namespace celray::python
