#pragma once
// Primary rays a whole 4x4 packet at a time, bit for bit the rays RayCamera::ray returns.
//
// RayCamera::ray unprojects each window position through inverse(projection * view) in double
// precision: glm computes M * (x, y, z, 1) as (c0 * x + c1 * y) + (c2 * z + c3), and z = -1 or +1
// turns the second bracket into the exact constants c3 - c2 and c3 + c2. So the products with the
// column's and the row's NDC coordinate can be tabled once per image and a pixel costs two adds per
// component plus the perspective divide, with the same roundings as the per-pixel call. The tables
// are the only state; a packet of rays is made from them by the unproject kernel
// (lane_kernels.hpp) without allocating.
//
// A camera whose rays are direct (RayCamera::unprojects() false: extreme planes or a far eye) has
// no tables; its packets are filled ray by ray from RayCamera::ray, which those cameras can afford.
#include <optional>
#include <vector>

#include <embree3/rtcore_ray.h>

#include <glm/glm.hpp>

#include "tracer/embree/kernel/ray_camera.hpp"

namespace celray {

constexpr int kPacketSize = 16;  // a 4x4 pixel block, lane = 4 * row + column

// A 4x4 block of primary rays as the grid tables it: for each of the four components, c0 * ndcX
// of the block's four columns and c1 * ndcY of its four rows, and the two constant brackets.
struct RayBlock {
    const double* column[4];
    const double* row[4];
    int firstColumn;    // columns left of the image (a block at a negative x; 0 to 3)
    int columns, rows;  // how many columns and rows from the block's corner lie left of the right and bottom edges
    glm::dvec4 nearConstant, farConstant;
};

class PrimaryRayGrid {
public:
    PrimaryRayGrid(const RayCamera& camera, int width, int height, int samples);

    // The 4x4 block whose top-left pixel is (bx, by), for sub-pixel sample (sx, sy); bx may be as
    // low as -3 (the renderer aligns blocks to the framebuffer's cache lines).
    RayBlock block(int bx, int by, int sx, int sy) const;

    // One ray, t in [0, 1] from the near to the far plane: the values the unproject kernel gives
    // the block's lanes, and those of RayCamera::ray for the same window position.
    void ray(int x, int y, int sx, int sy, glm::vec3& origin, glm::vec3& direction) const;

    // The camera's direct rays, where it has them; then block() must not be used.
    const RayCamera* directRays() const { return direct_ ? &*direct_ : nullptr; }
    // The block's rays from RayCamera::ray (direct rays), with hits cleared as unproject does.
    int fillDirect(int bx, int by, int sx, int sy, RTCRayHit16& packet, int* valid) const;

    int width() const { return width_; }
    int height() const { return height_; }

private:
    // c0 * ndcX per column and c1 * ndcY per row, for each sub-pixel offset, one array per
    // component so a packet loads its four columns and four rows as vectors. Three entries of
    // padding repeat the last column or row, and three more the first column, so a block at the
    // image edge reads finite values.
    const double* column(int sample, int component, int x) const;
    const double* row(int sample, int component, int y) const;
    std::vector<double> columns_, rows_;
    std::size_t columnStride_, rowStride_;
    glm::dvec4 nearConstant_, farConstant_;
    int width_, height_, samples_;
    std::optional<RayCamera> direct_;
};

// The rays the unproject kernel (variant as in shadingVariants(), -1 the best) makes for one
// block, copied out of Embree's packet: for tests, which compare them with RayCamera::ray.
struct PacketRays {
    float origin[3][kPacketSize], direction[3][kPacketSize];
    int valid[kPacketSize];
};
PacketRays packetRays(const PrimaryRayGrid& grid, int bx, int by, int sx, int sy, int variant = -1);

}  // namespace celray
