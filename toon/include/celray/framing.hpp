#pragma once
// Framing: a camera chosen from the geometry itself, for a bare mesh file (which has no camera) and
// for `--view` on any scene. The rule, in full in scenes/README.md ("A bare mesh file"):
//
//   * Axes. The principal axes of the surface (area-weighted: each triangle counts by its area, so
//     tessellation density does not tilt them). The model's up axis is the principal axis closest
//     to `up` below (default +Y: most files are Y-up); its front is, of the two left, the one closest
//     to cross(+X, up) (+Z for a Y-up file), signed towards it. The picture is never rolled: the
//     camera's up is `up` itself and front is the principal front turned level about it;
//     right = cross(up, front).
//     Where variances are equal within 1 % the axes inside that eigenspace are not defined by the
//     shape, and the directions closest to the references are taken (a sphere or a cube keeps the
//     file's axes). Ties go to the axis of larger extent.
//   * Direction. front, back, left, right or top of those axes; three-quarter is front turned 35
//     degrees about up towards the right and raised 25 degrees.
//   * Distance. The camera keeps its fovy and looks along the chosen direction; its eye is placed
//     so that the projection of every vertex spans exactly 85 % of the frame on the axis that
//     binds (the narrower one for a round model; a long model can bind on the wider one) and is
//     centred on both axes. Near and far enclose every vertex with a margin.
#include <string>

#include <glm/glm.hpp>

#include <celray/scene.hpp>

namespace celray {

enum class View { ThreeQuarter, Front, Back, Left, Right, Top };

// "three-quarter", "front", ...: the names of --view and of the Python module's frame().
const char* viewName(View view);

struct FramingOptions {
    View view = View::ThreeQuarter;
    glm::vec3 up{0.0f, 1.0f, 0.0f};  // the file's up: (0, 0, 1) frames a Z-up model upright
};

// Replaces eye, target, up, near and far of scene.camera (fovy and the image size are read, not
// changed) to frame every object's world-space geometry by the rule above. The scene needs at
// least one object with a mesh; the light is left where it is.
void frameScene(Scene& scene, const FramingOptions& options = {});
inline void frameScene(Scene& scene, View view) { frameScene(scene, FramingOptions{view, glm::vec3(0.0f, 1.0f, 0.0f)}); }

// Sets near and far so that every vertex in front of the eye lies between them with a margin
// (after moving the eye or target of a framed camera). Leaves them alone when nothing is in front.
void fitClipPlanes(Scene& scene);

// The light of a bare mesh: a point light behind the eye, above and to the right, at the viewing
// distance, so the seed's light direction is (0.4, 0.5, 0.77) in view space and all three bands show.
void placeLightBehindEye(Scene& scene);

}  // namespace celray
