// A loaded scene's glTF animation from Python: what it is, and the scene posed at a time or a
// frame, in place, as the command line poses a frame (so `traced.update(scene)` then refits the
// kept BVH, the moved objects' meshes being the same).
#include <cmath>
#include <string>

#include <celray/error.hpp>
#include <celray/animation.hpp>
#include <celray/scene_file.hpp>
#include "tracer/python/bindings.hpp"
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_binding.hpp"

namespace celray::python {

namespace {

const SceneAnimation& animationOf(const PyScene& s, const char* what) {
    if (!s.animation) throw Error(echoed(s.scene.source) + ": " + what + ": the scene has no glTF animation");
    return *s.animation;
}

}  // namespace

void bindAnimation(SceneClass& scene) {
    scene.def_property_readonly(
        "animation",
        [](const PyScene& s) -> py::object {
            if (!s.animation) return py::none();
            const AnimationSummary a = summarizeAnimation(*s.animation);
            py::dict d;
            d["name"] = a.name;
            d["duration"] = a.duration;
            d["fps"] = a.fps > 0.0 ? a.fps : 24.0;
            return std::move(d);
        },
        "The glTF animation load_scene found, as {\"name\", \"duration\" (seconds), \"fps\" (the scene file's, else 24)}; "
        "None when nothing is animated.");
    scene.def(
        "pose",
        [](PyScene& s, double seconds) {
            const SceneAnimation& animation = animationOf(s, "pose");
            if (!std::isfinite(seconds)) throw Error(echoed(s.scene.source) + ": pose: seconds must be a finite number");
            poseSceneAt(animation, seconds, s.scene);
        },
        py::arg("seconds"),
        "Poses the scene at `seconds` of its animation, in place: the animated objects' matrices (and a bare glTF "
        "scene's camera and lights, while the camera is the file's). Before the first key a channel holds its first "
        "value, after the last its last.");
    scene.def(
        "pose_frame",
        [](PyScene& s, int frame, const py::object& fps) {
            const SceneAnimation& animation = animationOf(s, "pose_frame");
            const AnimationSummary a = summarizeAnimation(animation);
            const double rate = fps.is_none() ? (a.fps > 0.0 ? a.fps : 24.0) : fps.cast<double>();
            if (!(rate >= 0.001 && rate <= 100000.0))
                throw Error(echoed(s.scene.source) + ": pose_frame: fps must be 0.001 to 100000");
            if (frame < 1) throw Error(echoed(s.scene.source) + ": pose_frame: frames count from 1");
            poseSceneAt(animation, double(frame - 1) / rate, s.scene);
        },
        py::arg("frame"), py::arg("fps") = py::none(),
        "Poses the scene at frame `frame` (from 1) of its animation: time (frame - 1) / fps, fps the scene file's or "
        "24 (as `celray render --frame K [--fps N]`).");
}

}  // namespace celray::python
