// A scene's objects from Python: meshes from NumPy arrays (through meshFromArrays, so they get the
// checks and repairs a mesh file gets), from mesh files, instances sharing another object's mesh,
// and a read-only view of what the scene holds.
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
    // A given name is also the object's name in outputs that name objects (Cryptomatte), as a
    // scene file's "name" is; without one they call it object<index>.
    if (!p.name.is_none()) object.name = label;
}

int addObject(PyScene& s, const py::object& positions, const py::object& triangles, const py::object& normals, const py::object& uvs,
              const py::object& matrix, const py::object& material, const py::object& materials, const py::object& slots,
              const py::object& lines, const py::object& name, const py::object& materialNames) {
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
    place(s, object, Placement{matrix, material, materials, lines, name}, label, nullptr);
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
                const py::object& lines, const py::object& name) {
    if (of < 0 || std::size_t(of) >= s.scene.objects.size())
        throw Error(echoed(s.scene.source) + ": add_instance: no object " + std::to_string(of) + " (the scene has " +
                    std::to_string(s.scene.objects.size()) + ")");
    const std::string label = objectLabel(s, name);
    SceneObject object;
    const SceneObject source = s.scene.objects[std::size_t(of)];
    place(s, object, Placement{matrix, material, materials, lines, name}, label, &source);
    object.mesh = source.mesh;
    s.scene.objects.push_back(std::move(object));
    s.names.push_back(label);
    return int(s.scene.objects.size() - 1);
}

int addMesh(PyScene& s, const std::filesystem::path& path, const py::object& matrix, const py::object& material,
            const py::object& materials, const py::object& lines, const py::object& name, bool flipNormals) {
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
    place(s, object, Placement{matrix, material, materials, lines, name}, label, &fileMaterials);
    object.mesh = std::move(loaded.mesh);
    s.scene.objects.push_back(std::move(object));
    s.names.push_back(label);
    return int(s.scene.objects.size() - 1);
}

// One object as the objects view shows it: a snapshot, so changing it cannot bypass the checks.
struct ObjectInfo {
    std::string name;
    std::size_t triangles = 0, vertices = 0;
    glm::mat4 model{1.0f};
    Material material;
    std::vector<Material> materials;
    std::optional<LineStyle> lines;
};

py::tuple objectsOf(const PyScene& s) {
    py::tuple objects(s.scene.objects.size());
    for (std::size_t i = 0; i < s.scene.objects.size(); ++i) {
        const SceneObject& o = s.scene.objects[i];
        objects[i] = py::cast(ObjectInfo{s.names[i], o.mesh ? o.mesh->triangleCount() : 0, o.mesh ? o.mesh->vertexCount() : 0, o.model,
                                         o.material, o.materials, o.lines});
    }
    return objects;
}

}  // namespace

void bindObjects(py::module_& m, SceneClass& scene) {
    py::class_<ObjectInfo> info(m, "SceneObject", "One object of a scene, read-only (scene.objects[i]): a snapshot taken when it was read.");
    info.def_readonly("name", &ObjectInfo::name, "The name it was given (or its mesh file, or \"objects[i]\").");
    info.def_readonly("triangle_count", &ObjectInfo::triangles, "Triangles after the mesh checks (zero-area ones are dropped).");
    info.def_readonly("vertex_count", &ObjectInfo::vertices, "Vertices of its mesh.");
    info.def_property_readonly("matrix", [](const ObjectInfo& o) { return fromMat4(o.model); },
                               "The (4, 4) model matrix, world = matrix @ [x, y, z, 1].");
    info.def_readonly("material", &ObjectInfo::material, "Its material (the first of materials when it has several).");
    info.def_readonly("materials", &ObjectInfo::materials, "One material per material slot, or empty: material for every slot.");
    info.def_property_readonly(
        "lines", [](const ObjectInfo& o) { return o.lines ? py::cast(*o.lines) : py::none(); }, "Its own LineStyle, or None: the scene's.");
    info.def("__repr__", [](const ObjectInfo& o) {
        return "<celray.SceneObject " + py::repr(py::str(o.name)).cast<std::string>() + ", " + std::to_string(o.triangles) + " triangles>";
    });

    scene.def_property_readonly("objects", &objectsOf, "The objects, a tuple of read-only celray.SceneObject snapshots.");
    scene.def("add_object", &addObject, py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(),
              py::arg("uvs") = py::none(), py::arg("matrix") = py::none(), py::arg("material") = py::none(),
              py::arg("materials") = py::none(), py::arg("material_slots") = py::none(), py::arg("lines") = py::none(),
              py::arg("name") = py::none(), py::arg("material_names") = py::none(),
              R"(Adds a mesh from arrays and returns its index.

positions (N, 3) numbers; triangles (M, 3) integers, counter-clockwise seen from the front;
normals (N, 3) or None (computed by OpenMesh's rule); uvs (N, 2) or None; matrix (4, 4), world =
matrix @ [x, y, z, 1], default identity; material a celray.Material, or materials one per slot with
material_slots (M,) integers; lines a LineStyle, False (none of its lines) or None (the scene's);
name for messages and the object's name in the passes' Cryptomatte (as a scene file's "name");
material_names one str per slot, the materials' names there (else "<name>/material<slot>"). The arrays get a mesh file's checks: NaN or inf, indices out of range and
counts that do not match raise celray.Error; zero-area triangles are dropped with a celray.Warning.)");
    scene.def("add_instance", &addInstance, py::arg("of"), py::arg("matrix") = py::none(), py::arg("material") = py::none(),
              py::arg("materials") = py::none(), py::arg("lines") = py::none(), py::arg("name") = py::none(),
              "Adds an object that shares object `of`'s mesh (one copy in memory however many use it; the tracer instances it "
              "when that pays) with its own matrix, and its own materials or, when none are given, `of`'s. Returns its index.");
    scene.def("add_mesh", &addMesh, py::arg("path"), py::arg("matrix") = py::none(), py::arg("material") = py::none(),
              py::arg("materials") = py::none(), py::arg("lines") = py::none(), py::arg("name") = py::none(),
              py::arg("flip_normals") = false,
              "Adds a mesh file (.obj .ply .off .stl ...) as an object; without material(s) it takes the file's own materials "
              "if it defines any, else the default Material. Returns its index.");
}

}  // namespace celray::python
