#include <celray/framing.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "toon/scene/principal_axes.hpp"
#include "toon/scene/view_names.hpp"
#include "toon/scene/world_geometry.hpp"

namespace celray {

namespace {

constexpr double kFill = 0.85;          // of the frame's half-extent (NDC 1) the binding axis spans
constexpr double kTurnDegrees = 35.0;   // three-quarter: front turned about up towards the right,
constexpr double kRaiseDegrees = 25.0;  // then raised towards up
constexpr double kInf = std::numeric_limits<double>::infinity();

struct ViewDirection {
    glm::dvec3 towardsEye;  // from the model to the eye, unit
    glm::dvec3 up;          // what lookAt gets as up
};

ViewDirection viewDirection(const PrincipalFrame& f, View view) {
    switch (view) {
        case View::Front: return {f.front, f.up};
        case View::Back: return {-f.front, f.up};
        case View::Left: return {-f.right, f.up};
        case View::Right: return {f.right, f.up};
        case View::Top: return {f.up, -f.front};  // a plan view: the front at the bottom of the image
        case View::ThreeQuarter: break;
    }
    const double turn = glm::radians(kTurnDegrees), raise = glm::radians(kRaiseDegrees);
    const glm::dvec3 level = std::cos(turn) * f.front + std::sin(turn) * f.right;
    return {std::cos(raise) * level + std::sin(raise) * f.up, f.up};
}

// The camera's axes as glm::lookAt builds them, around a point of the model. A vertex has x, y
// across and z along the view; an eye at (a, b, c) sees it inside the frustum shrunk to fill m
// when |x - a| <= m kx (z - c) and |y - b| <= m ky (z - c), with ky = tan(fovy / 2), kx = aspect ky.
struct Basis {
    glm::dvec3 origin, right, up, forward;
    glm::dvec3 local(const glm::dvec3& p) const {
        const glm::dvec3 q = p - origin;
        return {glm::dot(q, right), glm::dot(q, up), glm::dot(q, forward)};
    }
};

// P = max(x - m kx z) and Q = max(-x - m kx z): with both side planes touching a vertex, the eye is
// at a = (P - Q) / 2, c = -(P + Q) / (2 m kx). The same for y.
struct Extremes {
    double px = -kInf, qx = -kInf, py = -kInf, qy = -kInf;
    glm::dvec3 lo{kInf}, hi{-kInf};
};

// For the axis that does not bind, with the eye's depth c fixed: the fill m' at which both planes
// touch, so the model is centred on that axis too. g(m') = max(s - m' w) + max(-s - m' w), with
// w = k (z - c) > 0, is convex and decreasing; Newton steps from m' = 0 approach its root from below
// and, g being piecewise linear, end in a few passes.
struct Sides {
    double plus = -kInf, minus = -kInf, wPlus = 0.0, wMinus = 0.0;
};

double centreOffset(const Scene& scene, const Basis& basis, int axis, double k, double c, double scale) {
    auto sides = [&](double m) {
        return world::foldVertices(
            scene, Sides{},
            [&](Sides& s, const glm::dvec3& p) {
                const glm::dvec3 v = basis.local(p);
                const double w = k * (v.z - c);
                if (v[axis] - m * w > s.plus) s.plus = v[axis] - m * w, s.wPlus = w;
                if (-v[axis] - m * w > s.minus) s.minus = -v[axis] - m * w, s.wMinus = w;
            },
            [](Sides& into, const Sides& part) {
                if (part.plus > into.plus) into.plus = part.plus, into.wPlus = part.wPlus;
                if (part.minus > into.minus) into.minus = part.minus, into.wMinus = part.wMinus;
            });
    };
    double m = 0.0;
    Sides s = sides(m);
    for (int step = 0; step < 32 && s.plus + s.minus > 1e-12 * scale && s.wPlus + s.wMinus > 0.0; ++step) {
        m = std::min(kFill, m + (s.plus + s.minus) / (s.wPlus + s.wMinus));
        s = sides(m);
    }
    return 0.5 * (s.plus - s.minus);
}

}  // namespace

const char* viewName(View view) {
    switch (view) {
        case View::ThreeQuarter: return "three-quarter";
        case View::Front: return "front";
        case View::Back: return "back";
        case View::Left: return "left";
        case View::Right: return "right";
        case View::Top: return "top";
    }
    return "?";
}

bool parseView(const std::string& name, View& out) {
    for (View view : {View::Front, View::Back, View::Left, View::Right, View::Top, View::ThreeQuarter})
        if (name == viewName(view)) {
            out = view;
            return true;
        }
    return false;
}

std::string viewNames() { return "front, back, left, right, top, three-quarter"; }

void frameScene(Scene& scene, const FramingOptions& options) {
    const PrincipalFrame frame = principalFrame(scene, options.up);
    const ViewDirection direction = viewDirection(frame, options.view);
    Basis basis;
    basis.origin = frame.center;
    basis.forward = -direction.towardsEye;
    basis.right = glm::normalize(glm::cross(basis.forward, direction.up));
    basis.up = glm::cross(basis.right, basis.forward);

    Camera& camera = scene.camera;
    const double ky = std::tan(glm::radians(double(camera.fovy)) * 0.5);
    const double kx = ky * double(scene.image.width) / double(scene.image.height);
    const Extremes e = world::foldVertices(
        scene, Extremes{},
        [&](Extremes& x, const glm::dvec3& p) {
            const glm::dvec3 v = basis.local(p);
            x.px = std::max(x.px, v.x - kFill * kx * v.z);
            x.qx = std::max(x.qx, -v.x - kFill * kx * v.z);
            x.py = std::max(x.py, v.y - kFill * ky * v.z);
            x.qy = std::max(x.qy, -v.y - kFill * ky * v.z);
            x.lo = glm::min(x.lo, v);
            x.hi = glm::max(x.hi, v);
        },
        [](Extremes& into, const Extremes& part) {
            into.px = std::max(into.px, part.px), into.qx = std::max(into.qx, part.qx);
            into.py = std::max(into.py, part.py), into.qy = std::max(into.qy, part.qy);
            into.lo = glm::min(into.lo, part.lo), into.hi = glm::max(into.hi, part.hi);
        });
    const glm::dvec3 size = e.hi - e.lo;
    double scale = std::max({size.x, size.y, size.z});
    if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;  // every vertex in one point

    // The axis whose planes need the eye farther back binds; the other is centred at that depth.
    const double cx = -(e.px + e.qx) / (2.0 * kFill * kx), cy = -(e.py + e.qy) / (2.0 * kFill * ky);
    double a, b, c;
    if (cx <= cy) {
        c = cx, a = 0.5 * (e.px - e.qx);
        b = centreOffset(scene, basis, 1, ky, c, scale);
    } else {
        c = cy, b = 0.5 * (e.py - e.qy);
        a = centreOffset(scene, basis, 0, kx, c, scale);
    }
    c = std::min(c, e.lo.z - 1e-3 * scale);  // never on the nearest vertex (only a degenerate model gets here)

    const glm::dvec3 eye = basis.origin + a * basis.right + b * basis.up + c * basis.forward;
    camera.explicitMatrices = false;
    camera.eye = glm::vec3(eye);
    camera.target = glm::vec3(eye + (0.5 * (e.lo.z + e.hi.z) - c) * basis.forward);
    camera.up = glm::vec3(direction.up);
    fitClipPlanes(scene);
}

void fitClipPlanes(Scene& scene) {
    Camera& camera = scene.camera;
    const glm::dvec3 eye(camera.eye);
    const glm::dvec3 forward = glm::normalize(glm::dvec3(camera.target) - eye);
    struct Depths {
        double lo = kInf, hi = -kInf;
    };
    const Depths depth = world::foldVertices(
        scene, Depths{},
        [&](Depths& d, const glm::dvec3& p) {
            const double z = glm::dot(p - eye, forward);
            d.lo = std::min(d.lo, z), d.hi = std::max(d.hi, z);
        },
        [](Depths& into, const Depths& part) { into.lo = std::min(into.lo, part.lo), into.hi = std::max(into.hi, part.hi); });
    if (!(depth.hi > 0.0) || !std::isfinite(depth.hi)) return;  // nothing in front: the warning after the render says so
    const double nearest = std::max(depth.lo, 0.0);
    const double margin = 0.05 * (depth.hi - nearest) + 1e-3 * depth.hi;
    camera.near = float(std::max({nearest - margin, 0.5 * nearest, 1e-4 * depth.hi}));
    camera.far = float(depth.hi + margin);
}

void placeLightBehindEye(Scene& scene) {
    const Camera& camera = scene.camera;
    const glm::vec3 towardsEye = camera.eye - camera.target;
    const float distance = glm::length(towardsEye);
    const glm::vec3 back = towardsEye / distance;
    const glm::vec3 right = glm::normalize(glm::cross(-back, camera.up));
    const glm::vec3 up = glm::cross(right, -back);
    // In view space the seed's light direction is then (0.4, 0.5, 0.77): from the upper right, in front.
    Light& key = scene.keyLight();
    if (key.type == LightType::Directional) key.type = LightType::Point;  // the seed's w = 1: a spot stays one
    key.position = camera.eye + (0.4f * right + 0.5f * up + 0.77f * back) * distance;
}

}  // namespace celray
