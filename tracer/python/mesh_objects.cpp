// A scene's objects from Python: meshes from NumPy arrays (through meshFromArrays, so they get the
// checks and repairs a mesh file gets), from mesh files, instances sharing another object's mesh,
// and a view of what the scene holds (matrices settable).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_binding.hpp"

namespace celray::python {

namespace {

template <typename T>
T castAs(const py::object& value, const std::string& what, const char* expected) {
    try {
        return value.cast<T>();
    } catch (const py::cast_error&) {
        throw py::type_error(what + ": expected " + expected + ", got " + std::string(py::str(py::type::of(value).attr("__name__"))));
    }
}

// What add_object, add_instance and add_mesh share: transform, materials, lines and name.
struct Placement {
    const py::object& matrix;
    const py::object& material;
    const py::object& materials;
    const py::object& lines;
    const py::object& name;
    const py::object& toon;  // None, or a celray.Toon whose general model is the object's own
};

std::string objectLabel(const PyScene& s, const py::object& name) {
    return name.is_none() ? "objects[" + std::to_string(s.scene.objects.size()) + "]" : name.cast<std::string>();
}

// Fills the object's model matrix, materials and lines; `fallback` gives the materials when neither
// `material` nor `materials` is given.
void place(PyScene& s, SceneObject& object, const Placement& p, const std::string& label, const SceneObject* fallback) {
    const std::string what = echoed(label);
    if (!p.matrix.is_none()) object.model = toMat4(p.matrix, what + ": matrix");
    if (!p.material.is_none() && !p.materials.is_none()) throw Error(what + ": give material or materials, not both");
    if (!p.material.is_none()) {
        object.material = castAs<Material>(p.material, what + ": material", "a celray.Material");
    } else if (!p.materials.is_none()) {
        object.materials = castAs<std::vector<Material>>(p.materials, what + ": materials", "a list of celray.Material");
        if (object.materials.empty()) throw Error(what + ": materials: an empty list (give at least one Material)");
        object.material = object.materials.front();  // as a scene file's "materials" does
    } else if (fallback) {
        object.material = fallback->material;
        object.materials = fallback->materials;
    }
    if (p.lines.is_none()) {
        object.lines.reset();
    } else if (py::isinstance<py::bool_>(p.lines)) {
        LineStyle style = s.scene.lines;  // True: the scene's style, drawn; False: none of its lines
        style.enabled = p.lines.cast<bool>();
        object.lines = style;
    } else {
        object.lines = castAs<LineStyle>(p.lines, what + ": lines", "a celray.LineStyle, True, False or None");
        validateLineStyle(*object.lines, s.scene.source, "objects[" + std::to_string(s.scene.objects.size()) + "].lines");
    }
    if (p.toon.is_none()) {
        object.toon.reset();
    } else {
        const ToonPreset toon = castAs<ToonPreset>(p.toon, what + ": toon", "a celray.Toon or None");
        if (!toon.model) throw Error(what + ": toon: the celray.Toon has no general toon model (use cel, soft, or give bands)");
        object.toon = *toon.model;
    }
    // A given name is also the object's name in outputs that name objects (Cryptomatte), as a
    // scene file's "name" is; without one they call it object<index>.
    if (!p.name.is_none()) object.name = label;
}

int addObject(PyScene& s, const py::object& positions, const py::object& triangles, const py::object& normals, const py::object& uvs,
              const py::object& matrix, const py::object& material, const py::object& materials, const py::object& slots,
              const py::object& lines, const py::object& name, const py::object& materialNames, const py::object& toon) {
    const std::string label = objectLabel(s, name);
    const std::string what = echoed(label);
    MeshArrays arrays;
    arrays.positions = vec3Rows(positions, what + ": positions");
    arrays.triangles = triangleRows(triangles, what + ": triangles");
    if (!normals.is_none()) arrays.normals = vec3Rows(normals, what + ": normals");
    if (!uvs.is_none()) arrays.texcoords = vec2Rows(uvs, what + ": uvs");
    if (!slots.is_none()) arrays.materialSlots = slotValues(slots, what + ": material_slots");
    // The slots' names, as a mesh file's materials name them (the passes' Cryptomatte names).
    if (!materialNames.is_none())
        arrays.materialNames = castAs<std::vector<std::string>>(materialNames, what + ": material_names", "a list of str");
    SceneObject object;
    place(s, object, Placement{matrix, material, materials, lines, name, toon}, label, nullptr);
    LoadedMesh loaded;
    {
        py::gil_scoped_release release;  // normals of a large mesh take a while
        loaded = meshFromArrays(std::move(arrays), label);
    }
    warnLines(loaded.warnings);
    object.mesh = std::move(loaded.mesh);
    s.scene.objects.push_back(std::move(object));
    s.names.push_back(label);
    return int(s.scene.objects.size() - 1);
}

int addInstance(PyScene& s, int of, const py::object& matrix, const py::object& material, const py::object& materials,
                const py::object& lines, const py::object& name, const py::object& toon) {
    if (of < 0 || std::size_t(of) >= s.scene.objects.size())
        throw Error(echoed(s.scene.source) + ": add_instance: no object " + std::to_string(of) + " (the scene has " +
                    std::to_string(s.scene.objects.size()) + ")");
    const std::string label = objectLabel(s, name);
    SceneObject object;
    const SceneObject source = s.scene.objects[std::size_t(of)];
    place(s, object, Placement{matrix, material, materials, lines, name, toon}, label, &source);
    object.mesh = source.mesh;
    s.scene.objects.push_back(std::move(object));
    s.names.push_back(label);
    return int(s.scene.objects.size() - 1);
}

int addMesh(PyScene& s, const std::filesystem::path& path, const py::object& matrix, const py::object& material,
            const py::object& materials, const py::object& lines, const py::object& name, bool flipNormals, const py::object& toon) {
    MeshLoadOptions options;
    options.flipNormals = flipNormals;
    LoadedMesh loaded;
    {
        py::gil_scoped_release release;
        loaded = loadMesh(path.string(), options);
    }
    warnLines(loaded.warnings);
    const std::string label = name.is_none() ? path.string() : name.cast<std::string>();
    SceneObject object;
    // A mesh file's own materials (an OBJ's MTL, a glTF's) when none is given, as in a scene file.
    SceneObject fileMaterials;
    if (!loaded.mesh->fileMaterials.empty()) {
        fileMaterials.materials = loaded.mesh->fileMaterials;
        fileMaterials.material = fileMaterials.materials.front();
    }
    place(s, object, Placement{matrix, material, materials, lines, name, toon}, label, &fileMaterials);
    object.mesh = std::move(loaded.mesh);
    s.scene.objects.push_back(std::move(object));
    s.names.push_back(label);
    return int(s.scene.objects.size() - 1);
}

// One object of a scene as scene.objects shows it: a view of the scene's object by index, so it
// reads what the scene holds now; its matrix can be set (checked as add_object checks it), the
// rest is read-only (materials and lines are given when the object is added).
struct ObjectView {
    std::shared_ptr<PyScene> scene;
    std::size_t index = 0;
    const SceneObject& object() const { return scene->scene.objects.at(index); }
};

py::tuple objectsOf(const std::shared_ptr<PyScene>& s) {
    py::tuple objects(s->scene.objects.size());
    for (std::size_t i = 0; i < s->scene.objects.size(); ++i) objects[i] = py::cast(ObjectView{s, i});
    return objects;
}

// A copy marked read-only: `scene.objects[i].matrix[0, 3] = x` raises instead of editing a copy.
py::array readOnlyMatrix(const glm::mat4& model) {
    py::array matrix = fromMat4(model);
    matrix.attr("setflags")(py::arg("write") = false);
    return matrix;
}

}  // namespace

void bindObjects(py::module_& m, SceneClass& scene) {
    py::class_<ObjectView> info(m, "SceneObject",
                                "One object of a scene (scene.objects[i]): a view of the scene's object; its matrix can be set, the rest is read-only.");
    info.def_property_readonly("name", [](const ObjectView& o) { return o.scene->names.at(o.index); },
                               "The name it was given (or its mesh file, or \"objects[i]\").");
    info.def_property_readonly("triangle_count", [](const ObjectView& o) { return o.object().mesh ? o.object().mesh->triangleCount() : 0; },
                               "Triangles after the mesh checks (zero-area ones are dropped).");
    info.def_property_readonly("vertex_count", [](const ObjectView& o) { return o.object().mesh ? o.object().mesh->vertexCount() : 0; },
                               "Vertices of its mesh.");
    info.def_property(
        "matrix", [](const ObjectView& o) { return readOnlyMatrix(o.object().model); },
        [](ObjectView& o, const py::object& matrix) {
            const glm::mat4 model = toMat4(matrix, echoed(o.scene->names.at(o.index)) + ": matrix");
            o.scene->scene.objects.at(o.index).model = model;
        },
        "The (4, 4) model matrix, world = matrix @ [x, y, z, 1]. Set it to move the object (a TraceScene then needs "
        "traced.update(scene)); the array read is a read-only copy, so editing it in place raises.");
    info.def_property_readonly("material", [](const ObjectView& o) { return o.object().material; },
                               "Its material (the first of materials when it has several), a copy.");
    info.def_property_readonly("materials", [](const ObjectView& o) { return o.object().materials; },
                               "One material per material slot, or empty: material for every slot (copies).");
    info.def_property_readonly(
        "lines", [](const ObjectView& o) { return o.object().lines ? py::cast(*o.object().lines) : py::none(); },
        "Its own LineStyle (a copy), or None: the scene's.");
    info.def("__repr__", [](const ObjectView& o) {
        return "<celray.SceneObject " + py::repr(py::str(o.scene->names.at(o.index))).cast<std::string>() + ", " +
               std::to_string(o.object().mesh ? o.object().mesh->triangleCount() : 0) + " triangles>";
    });

    scene.def_property_readonly("objects", &objectsOf,
                                "The objects, a tuple of celray.SceneObject views (scene.objects[i].matrix = M moves one).");
    scene.def("add_object", &addObject, py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(),
              py::arg("uvs") = py::none(), py::arg("matrix") = py::none(), py::arg("material") = py::none(),
              py::arg("materials") = py::none(), py::arg("material_slots") = py::none(), py::arg("lines") = py::none(),
              py::arg("name") = py::none(), py::arg("material_names") = py::none(), py::arg("toon") = py::none(),
              R"(Adds a mesh from arrays and returns its index.

positions (N, 3) numbers; triangles (M, 3) integers, counter-clockwise seen from the front;
normals (N, 3) or None (computed by OpenMesh's rule); uvs (N, 2) or None; matrix (4, 4), world =
matrix @ [x, y, z, 1], default identity; material a celray.Material, or materials one per slot with
material_slots (M,) integers; lines a LineStyle, False (none of its lines) or None (the scene's);
name for messages and the object's name in the passes' Cryptomatte (as a scene file's "name");
material_names one str per slot, the materials' names there (else "<name>/material<slot>"); toon None (the scene's model)
or a celray.Toon whose general model shades this object (a material's own wins). The arrays get a mesh file's checks: NaN or inf, indices out of range and
counts that do not match raise celray.Error; zero-area triangles are dropped with a celray.Warning.)");
    scene.def("add_instance", &addInstance, py::arg("of"), py::arg("matrix") = py::none(), py::arg("material") = py::none(),
              py::arg("materials") = py::none(), py::arg("lines") = py::none(), py::arg("name") = py::none(), py::arg("toon") = py::none(),
              "Adds an object that shares object `of`'s mesh (one copy in memory however many use it; the tracer instances it "
              "when that pays) with its own matrix, and its own materials or, when none are given, `of`'s. Returns its index.");
    scene.def("add_mesh", &addMesh, py::arg("path"), py::arg("matrix") = py::none(), py::arg("material") = py::none(),
              py::arg("materials") = py::none(), py::arg("lines") = py::none(), py::arg("name") = py::none(),
              py::arg("flip_normals") = false, py::arg("toon") = py::none(),
              "Adds a mesh file (.obj .ply .off .stl ...) as an object; without material(s) it takes the file's own materials "
              "if it defines any, else the default Material. Returns its index.");
}

}  // namespace celray::python
