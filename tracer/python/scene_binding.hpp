#pragma once
// celray.Scene: a celray::Scene and the names of its objects (the C++ scene has none; Python users
// and the Blender add-on name objects for messages and lookups).
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <celray/scene.hpp>
#include <celray/scene_file.hpp>

namespace celray::python {

namespace py = pybind11;

struct PyScene {
    Scene scene;
    std::vector<std::string> names;  // one per object
    std::shared_ptr<const SceneAnimation> animation;  // a loaded glTF animation; null: none
};

using SceneClass = py::class_<PyScene, std::shared_ptr<PyScene>>;

// add_object, add_instance, add_mesh and the read-only objects view (mesh_objects.cpp).
void bindObjects(py::module_& m, SceneClass& scene);
// Scene.animation, Scene.pose, Scene.pose_frame (animation_binding.cpp).
void bindAnimation(SceneClass& scene);

}  // namespace celray::python
