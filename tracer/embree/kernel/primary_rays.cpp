#include "tracer/embree/kernel/primary_rays.hpp"

#include <algorithm>
#include <limits>

namespace celray {

PrimaryRayGrid::PrimaryRayGrid(const RayCamera& camera, int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
    if (!camera.unprojects()) {
        direct_ = camera;
        return;
    }
    // The same matrix RayCamera builds, by the same expression, so every entry is the same double.
    const glm::dmat4 m = glm::inverse(glm::dmat4(camera.projection()) * glm::dmat4(camera.view()));
    // (c2 * -1 + c3 * 1) and (c2 * 1 + c3 * 1): multiplying by one is exact, so these are the
    // bracket glm adds last.
    nearConstant_ = -m[2] + m[3];
    farConstant_ = m[2] + m[3];
    const double w = double(width), h = double(height);
    columnStride_ = std::size_t(width) + 6;
    rowStride_ = std::size_t(height) + 3;
    columns_.resize(std::size_t(samples) * 4 * columnStride_);
    rows_.resize(std::size_t(samples) * 4 * rowStride_);
    for (int s = 0; s < samples; ++s) {
        const double offset = (s + 0.5) / samples;
        for (int x = -3; x < width + 3; ++x) {
            const double ndcX = 2.0 * (std::clamp(x, 0, width - 1) + offset) / w - 1.0;
            const glm::dvec4 product = m[0] * ndcX;
            for (int k = 0; k < 4; ++k) columns_[(std::size_t(s) * 4 + k) * columnStride_ + std::size_t(x + 3)] = product[k];
        }
        for (int y = 0; y < height + 3; ++y) {
            // Image row y is OpenGL window row height - 1 - y.
            const double ndcY = 2.0 * ((height - 1 - std::min(y, height - 1)) + offset) / h - 1.0;
            const glm::dvec4 product = m[1] * ndcY;
            for (int k = 0; k < 4; ++k) rows_[(std::size_t(s) * 4 + k) * rowStride_ + y] = product[k];
        }
    }
}

const double* PrimaryRayGrid::column(int sample, int component, int x) const {
    return &columns_[(std::size_t(sample) * 4 + std::size_t(component)) * columnStride_ + std::size_t(x + 3)];
}

const double* PrimaryRayGrid::row(int sample, int component, int y) const {
    return &rows_[(std::size_t(sample) * 4 + std::size_t(component)) * rowStride_ + std::size_t(y)];
}

void PrimaryRayGrid::ray(int x, int y, int sx, int sy, glm::vec3& origin, glm::vec3& direction) const {
    if (direct_) {
        const PrimaryRay r = direct_->ray(x + (sx + 0.5) / samples_, (height_ - 1 - y) + (sy + 0.5) / samples_);
        origin = r.origin;
        direction = r.direction;
        return;
    }
    glm::dvec4 sum;
    for (int k = 0; k < 4; ++k) sum[k] = *column(sx, k, x) + *row(sy, k, y);
    const glm::dvec4 nearPoint = sum + nearConstant_;
    const glm::dvec4 farPoint = sum + farConstant_;
    const glm::dvec3 n = glm::dvec3(nearPoint) / nearPoint.w;
    const glm::dvec3 f = glm::dvec3(farPoint) / farPoint.w;
    origin = glm::vec3(n);
    direction = glm::vec3(f - n);
}

RayBlock PrimaryRayGrid::block(int bx, int by, int sx, int sy) const {
    RayBlock block;
    // A block that starts past the right or bottom edge has no valid lane, but its lanes still load
    // four table entries: point them inside the padded tables.
    const int tableX = std::min(bx, width_ - 1), tableY = std::min(by, height_ - 1);
    for (int k = 0; k < 4; ++k) {
        block.column[k] = column(sx, k, tableX);
        block.row[k] = row(sy, k, tableY);
    }
    block.firstColumn = bx < 0 ? -bx : 0;
    block.columns = width_ - bx;
    block.rows = height_ - by;
    block.nearConstant = nearConstant_;
    block.farConstant = farConstant_;
    return block;
}

int PrimaryRayGrid::fillDirect(int bx, int by, int sx, int sy, RTCRayHit16& packet, int* valid) const {
    RTCRay16& r = packet.ray;
    int live = 0;
    for (int lane = 0; lane < kPacketSize; ++lane) {
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        const bool inside = x >= 0 && x < width_ && y < height_;
        // Lanes outside the image still get a finite ray: Embree checks every lane it is handed.
        const PrimaryRay ray = direct_->ray(std::clamp(x, 0, width_ - 1) + (sx + 0.5) / samples_,
                                            (height_ - 1 - std::min(y, height_ - 1)) + (sy + 0.5) / samples_);
        const bool traced = inside && ray.tfar >= ray.tnear;
        r.org_x[lane] = ray.origin.x, r.org_y[lane] = ray.origin.y, r.org_z[lane] = ray.origin.z;
        r.dir_x[lane] = ray.direction.x, r.dir_y[lane] = ray.direction.y, r.dir_z[lane] = ray.direction.z;
        r.tnear[lane] = ray.tnear;
        r.tfar[lane] = traced ? ray.tfar : -std::numeric_limits<float>::infinity();
        r.time[lane] = 0.0f;
        r.mask[lane] = 0xFFFFFFFFu;
        r.id[lane] = unsigned(lane);
        r.flags[lane] = 0;
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
        // A pixel the camera has no ray for (tfar = -inf) misses everything: it shows the background.
        valid[lane] = inside ? -1 : 0;
        live += inside;
    }
    return live;
}

}  // namespace celray
