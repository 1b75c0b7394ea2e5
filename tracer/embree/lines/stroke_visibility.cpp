#include "tracer/embree/lines/stroke_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracer/embree/bvh/hit_object.hpp"

namespace celray {

namespace {

constexpr double kRelativeOffset = 1e-4;  // of the distance along the ray
constexpr double kSceneOffset = 1e-6;     // of the scene's largest coordinate
constexpr double kSampleSpacing = 2.0;    // pixels between the samples of an edge
constexpr int kBisections = 7;
constexpr int kMostSamples = 1 << 14;
constexpr int kMostSkips = 16;          // own-surface hits passed along one ray
constexpr double kLocalDistance = 0.01; // the own surface skipped: within this part of the distance from the eye
constexpr double kGrazing = 0.1;        // and met at a cosine below this (within about 6 degrees)

// The near plane's distance along the view axis, from the projection (explicit matrices have no
// near of their own): where the clip volume's depth is -1, for a perspective or a parallel one.
double nearPlane(const glm::dmat4& p) {
    return p[3][3] == 0.0 ? p[3][2] / (p[2][2] - 1.0) : (p[3][2] + 1.0) / p[2][2];
}

}  // namespace

StrokeVisibility::StrokeVisibility(RTCScene scene, const InstanceTable& instances, const Camera& camera, int width, int height, double sceneScale)
    : scene_(scene),
      instances_(instances),
      facing_(CameraFacing::of(camera, width, height)),
      view_(camera.view()),
      near_(nearPlane(glm::dmat4(camera.projection(width, height)))),
      viewProjection_(glm::dmat4(camera.projection(width, height)) * glm::dmat4(camera.view())),
      width_(width),
      height_(height),
      sceneScale_(sceneScale) {}

glm::dvec2 StrokeVisibility::project(const glm::dvec3& point) const {
    const glm::dvec4 clip = viewProjection_ * glm::dvec4(point, 1.0);
    return {(clip.x / clip.w + 1.0) * 0.5 * width_, (1.0 - clip.y / clip.w) * 0.5 * height_};
}

bool StrokeVisibility::visible(const glm::dvec3& point, std::uint32_t object, double localRadius) const {
    const glm::dvec4 clip = viewProjection_ * glm::dvec4(point, 1.0);
    if (!(clip.w > 0.0) || clip.z < -clip.w || clip.z > clip.w) return false;
    const glm::dvec2 pixel = project(point);
    if (!(pixel.x >= 0.0 && pixel.x <= width_ && pixel.y >= 0.0 && pixel.y <= height_)) return false;
    // The ray is made here in double straight at the point, not through the camera's unprojection
    // of its pixel: that float ray runs from the near to the far plane and misses a point by up to
    // 1e-7 of the far distance, which at a contour (the ray grazing both faces) is enough to pass
    // through one of the point's own faces.
    const double depth = -(view_ * glm::dvec4(point, 1.0)).z;  // along the view axis
    if (!(depth > near_)) return false;
    glm::dvec3 origin, direction;
    double tnear, t;
    if (facing_.perspective) {
        origin = facing_.eye, direction = point - facing_.eye;
        tnear = near_ / depth, t = 1.0;
    } else {
        direction = facing_.direction;
        origin = point - direction * (depth - near_);
        tnear = 0.0, t = depth - near_;
    }
    const double offset = kRelativeOffset * glm::length(point - origin) + kSceneOffset * sceneScale_;
    const double tfar = t - offset / glm::length(direction);
    if (tfar <= tnear) return true;  // nothing fits between the near plane and the point

    // The first surface along the ray hides the point, unless it is the point's own surface close
    // by and met at a grazing angle: near a contour the ray grazes the faces around the edge, and on
    // a fine mesh (or in the float rounding of nearly coplanar faces) it passes under the next few
    // of them: a fold too small to see. A face met at a steeper angle hides the point however near it is (a hidden
    // edge that ends at a corner of the outline stays hidden up to the corner).
    // Beyond the radius any surface hides the point: one occlusion ray there, which stops at its
    // first hit; only the short stretch within the radius needs the nearest hits one by one.
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const double local = std::max(tnear, tfar - localRadius / glm::length(direction));
    if (local > tnear) {
        RTCRay r{};
        r.org_x = float(origin.x), r.org_y = float(origin.y), r.org_z = float(origin.z);
        r.dir_x = float(direction.x), r.dir_y = float(direction.y), r.dir_z = float(direction.z);
        r.tnear = float(tnear);
        r.tfar = float(local);
        r.mask = 0xFFFFFFFFu;
        rtcOccluded1(scene_, &context, &r);
        if (!(r.tfar >= 0.0f)) return false;  // Embree sets tfar to -inf when something is in the way
    }
    float from = float(local);
    for (int skipped = 0; skipped < kMostSkips; ++skipped) {
        RTCRayHit rh{};
        rh.ray.org_x = float(origin.x), rh.ray.org_y = float(origin.y), rh.ray.org_z = float(origin.z);
        rh.ray.dir_x = float(direction.x), rh.ray.dir_y = float(direction.y), rh.ray.dir_z = float(direction.z);
        rh.ray.tnear = from;
        rh.ray.tfar = float(tfar);
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return true;
        const glm::dvec3 hit = origin + direction * double(rh.ray.tfar);
        if (resolveHit(instances_, rh.hit) != object || glm::length(hit - point) > localRadius) return false;
        const glm::dvec3 normal(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        if (std::fabs(glm::dot(normal, direction)) > kGrazing * glm::length(normal) * glm::length(direction)) return false;
        from = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity());
    }
    return true;
}

std::vector<std::pair<double, double>> StrokeVisibility::visibleIntervals(const glm::dvec3& a, const glm::dvec3& b,
                                                                          std::uint32_t object, std::size_t& rays) const {
    std::vector<std::pair<double, double>> intervals;
    // The part in front of the near plane and behind the far one: clip z + w and w - z are linear in u.
    const glm::dvec4 ca = viewProjection_ * glm::dvec4(a, 1.0), cb = viewProjection_ * glm::dvec4(b, 1.0);
    double lo = 0.0, hi = 1.0;
    for (const auto& [fa, fb] : {std::pair{ca.z + ca.w, cb.z + cb.w}, std::pair{ca.w - ca.z, cb.w - cb.z}}) {
        if (fa < 0.0 && fb < 0.0) return intervals;
        if (fa < 0.0) lo = std::max(lo, fa / (fa - fb));
        if (fb < 0.0) hi = std::min(hi, fa / (fa - fb));
    }
    if (!(lo < hi)) return intervals;
    auto at = [&a, &b](double u) { return a + (b - a) * u; };
    // The point's own surface is skipped within a small part of the distance from the eye: met at a
    // grazing angle, such a face lies within a thousandth of the distance of the point, under a pixel.
    const double radius = kLocalDistance * glm::length(at(0.5) - facing_.eye);
    auto seen = [&](double u) { return visible(at(u), object, radius); };
    const double pixels = glm::length(project(at(lo)) - project(at(hi)));
    const int n = int(std::clamp(std::ceil(pixels / kSampleSpacing), 1.0, double(kMostSamples)));
    auto sampleU = [&](int i) { return lo + (hi - lo) * (i + 0.5) / n; };

    bool open = false;
    double start = lo;
    bool previous = false;
    for (int i = 0; i < n; ++i) {
        const double u = sampleU(i);
        const bool isSeen = seen(u);
        ++rays;
        if (i == 0) {
            previous = isSeen;
            if (isSeen) open = true, start = lo;
            continue;
        }
        if (isSeen != previous) {
            // The change lies between the two samples: bisect to where it is.
            double u0 = sampleU(i - 1), u1 = u;
            for (int step = 0; step < kBisections; ++step) {
                const double mid = 0.5 * (u0 + u1);
                (seen(mid) == previous ? u0 : u1) = mid;
                ++rays;
            }
            const double change = 0.5 * (u0 + u1);
            if (open) intervals.push_back({start, change}), open = false;
            else open = true, start = change;
            previous = isSeen;
        }
    }
    if (open) intervals.push_back({start, hi});
    return intervals;
}

}  // namespace celray
