#include "tracer/embree/lines/stroke_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace celray {

namespace {

constexpr double kRelativeOffset = 1e-4;  // of the distance along the ray
constexpr double kSceneOffset = 1e-6;     // of the scene's largest coordinate
constexpr double kSampleSpacing = 1.0;    // pixels between the samples of an edge
constexpr int kBisections = 8;
constexpr int kMostSamples = 1 << 14;

}  // namespace

StrokeVisibility::StrokeVisibility(RTCScene scene, const Camera& camera, int width, int height, double sceneScale)
    : scene_(scene),
      camera_(camera, width, height),
      viewProjection_(glm::dmat4(camera.projection(width, height)) * glm::dmat4(camera.view())),
      width_(width),
      height_(height),
      sceneScale_(sceneScale) {}

glm::dvec2 StrokeVisibility::project(const glm::dvec3& point) const {
    const glm::dvec4 clip = viewProjection_ * glm::dvec4(point, 1.0);
    return {(clip.x / clip.w + 1.0) * 0.5 * width_, (1.0 - clip.y / clip.w) * 0.5 * height_};
}

bool StrokeVisibility::visible(const glm::dvec3& point) const {
    const glm::dvec4 clip = viewProjection_ * glm::dvec4(point, 1.0);
    if (!(clip.w > 0.0) || clip.z < -clip.w || clip.z > clip.w) return false;
    const glm::dvec2 pixel = project(point);
    if (!(pixel.x >= 0.0 && pixel.x <= width_ && pixel.y >= 0.0 && pixel.y <= height_)) return false;
    const PrimaryRay ray = camera_.ray(pixel.x, height_ - pixel.y);  // window coordinates: origin bottom-left
    if (!(ray.tfar > -std::numeric_limits<float>::infinity())) return false;
    const glm::dvec3 origin(ray.origin), direction(ray.direction);
    const double lengthSquared = glm::dot(direction, direction);
    if (!(lengthSquared > 0.0)) return false;
    const double t = glm::dot(point - origin, direction) / lengthSquared;
    const double offset = kRelativeOffset * glm::length(point - origin) + kSceneOffset * sceneScale_;
    const double tfar = t - offset / std::sqrt(lengthSquared);
    if (tfar <= double(ray.tnear)) return true;  // nothing fits between the near plane and the point

    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r{};
    r.org_x = ray.origin.x, r.org_y = ray.origin.y, r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x, r.dir_y = ray.direction.y, r.dir_z = ray.direction.z;
    r.tnear = ray.tnear;
    r.tfar = float(tfar);
    r.mask = 0xFFFFFFFFu;
    rtcOccluded1(scene_, &context, &r);
    return r.tfar >= 0.0f;  // Embree sets tfar to -inf when something is in the way
}

std::vector<std::pair<double, double>> StrokeVisibility::visibleIntervals(const glm::dvec3& a, const glm::dvec3& b,
                                                                          std::size_t& rays) const {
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
    const double pixels = glm::length(project(at(lo)) - project(at(hi)));
    const int n = int(std::clamp(std::ceil(pixels / kSampleSpacing), 1.0, double(kMostSamples)));
    auto sampleU = [&](int i) { return lo + (hi - lo) * (i + 0.5) / n; };

    bool open = false;
    double start = lo;
    bool previous = false;
    for (int i = 0; i < n; ++i) {
        const double u = sampleU(i);
        const bool seen = visible(at(u));
        ++rays;
        if (i == 0) {
            previous = seen;
            if (seen) open = true, start = lo;
            continue;
        }
        if (seen != previous) {
            // The change lies between the two samples: bisect to where it is.
            double u0 = sampleU(i - 1), u1 = u;
            for (int step = 0; step < kBisections; ++step) {
                const double mid = 0.5 * (u0 + u1);
                (visible(at(mid)) == previous ? u0 : u1) = mid;
                ++rays;
            }
            const double change = 0.5 * (u0 + u1);
            if (open) intervals.push_back({start, change}), open = false;
            else open = true, start = change;
            previous = seen;
        }
    }
    if (open) intervals.push_back({start, hi});
    return intervals;
}

}  // namespace celray
