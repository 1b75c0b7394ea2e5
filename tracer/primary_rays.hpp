#pragma once
// Primary rays a whole 4x4 packet at a time, bit for bit the rays RayCamera::ray returns.
//
// RayCamera::ray unprojects each window position through inverse(projection * view) in double
// precision: glm computes M * (x, y, z, 1) as (c0 * x + c1 * y) + (c2 * z + c3), and z = -1 or +1
// turns the second bracket into the exact constants c3 - c2 and c3 + c2. So the products with the
// column's and the row's NDC coordinate can be tabled once per image and a pixel costs two adds per
// component plus the perspective divide, with the same roundings as the per-pixel call. The tables
// are the only state; filling a packet allocates nothing. Private to tracer/.
#include <embree3/rtcore.h>

#include <vector>

#include <glm/glm.hpp>

#include "tracer/ray_camera.hpp"

namespace celray {

struct LaneKernels;

constexpr int kPacketSize = 16;  // a 4x4 pixel block, lane = 4 * row + column

class PrimaryRayGrid {
public:
    PrimaryRayGrid(const RayCamera& camera, int width, int height, int samples);

    // Fills the rays of the 4x4 block whose top-left pixel is (bx, by) for sub-pixel sample
    // (sx, sy), t in [0, 1], and clears the hits (geomID = RTC_INVALID_GEOMETRY_ID). Lanes outside
    // the image get tfar = -inf and valid = 0; the others valid = -1. Returns the number of live lanes.
    int fill(int bx, int by, int sx, int sy, RTCRayHit16& packet, int* valid) const;

    // One ray (for the single-ray reference path and tests): same values as fill().
    void ray(int x, int y, int sx, int sy, glm::vec3& origin, glm::vec3& direction) const;

    int width() const { return width_; }
    int height() const { return height_; }

private:
    // c0 * ndcX per column and c1 * ndcY per row, for each sub-pixel offset, one array per
    // component so a packet loads its four columns and four rows as vectors. Three entries of
    // padding repeat the last column or row, so a block at the image edge reads finite values.
    const double* column(int sample, int component, int x) const;
    const double* row(int sample, int component, int y) const;
    std::vector<double> columns_, rows_;
    std::size_t columnStride_, rowStride_;
    glm::dvec4 nearConstant_, farConstant_;
    const LaneKernels* kernels_;
    int width_, height_, samples_;
};

// Debian's Embree keeps its internal asserts on: an inactive lane must still hold a valid ray
// (finite origin and direction, tnear <= +inf, tfar = -inf).
void disableLane(RTCRay16& ray, int lane);

}  // namespace celray
