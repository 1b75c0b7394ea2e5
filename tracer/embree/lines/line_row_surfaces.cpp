#include "tracer/embree/lines/line_row_surfaces.hpp"

#include <algorithm>
#include <cmath>

namespace celray {

GridColumns::GridColumns(const RayCamera::Row& anyRow, const std::vector<double>& windowX) {
    for (int c = 0; c < 4; ++c) step[c].resize(windowX.size());
    for (std::size_t i = 0; i < windowX.size(); ++i) {
        const double ndcX = 2.0 * windowX[i] / anyRow.width - 1.0;
        for (int c = 0; c < 4; ++c) step[c][i] = ndcX * anyRow.step[c];
    }
}

RowSurfaces::RowSurfaces(int width)
    : px_(std::size_t(width)), py_(std::size_t(width)), pz_(std::size_t(width)), nx_(std::size_t(width)), ny_(std::size_t(width)),
      nz_(std::size_t(width)), distanceSquared_(std::size_t(width)), magnitude_(std::size_t(width)), uncertain_(std::size_t(width)),
      material_(std::size_t(width)) {}

namespace {

struct SurfaceArrays {
    double *px, *py, *pz, *nx, *ny, *nz, *distanceSquared, *magnitude;
    std::uint8_t* uncertain;
};

// The arithmetic of RayCamera::rayInRow, decodeOctNormal and LineFeatures::fromHit for points
// [first, last] of a row, without branches so that it vectorises; compiled for AVX-512 and AVX2
// too (each lane rounds as the scalar code, and the test's margin would cover it if it did not).
__attribute__((target_clones("avx512f", "avx2", "default"))) void computeSpan(const LineHit* __restrict hits, const RayCamera::Row& row,
                                                                              const GridColumns& columns, int first, int last,
                                                                              SurfaceArrays out) {
    const double* __restrict s0 = columns.step[0].data();
    const double* __restrict s1 = columns.step[1].data();
    const double* __restrict s2 = columns.step[2].data();
    const double* __restrict s3 = columns.step[3].data();
    const double nearBaseX = row.nearBase.x, nearBaseY = row.nearBase.y, nearBaseZ = row.nearBase.z, nearBaseW = row.nearBase.w;
    const double farBaseX = row.farBase.x, farBaseY = row.farBase.y, farBaseZ = row.farBase.z, farBaseW = row.farBase.w;
    double* __restrict px = out.px;
    double* __restrict py = out.py;
    double* __restrict pz = out.pz;
    double* __restrict nx = out.nx;
    double* __restrict ny = out.ny;
    double* __restrict nz = out.nz;
    double* __restrict distanceSquared = out.distanceSquared;
    double* __restrict magnitude = out.magnitude;
    std::uint8_t* __restrict uncertain = out.uncertain;
#pragma GCC ivdep
    for (int i = first; i <= last; ++i) {
        const double nearW = nearBaseW + s3[i], farW = farBaseW + s3[i];
        const double nearX = (nearBaseX + s0[i]) / nearW, nearY = (nearBaseY + s1[i]) / nearW, nearZ = (nearBaseZ + s2[i]) / nearW;
        const double farX = (farBaseX + s0[i]) / farW, farY = (farBaseY + s1[i]) / farW, farZ = (farBaseZ + s2[i]) / farW;
        const double ox = double(float(nearX)), oy = double(float(nearY)), oz = double(float(nearZ));
        const double dx = double(float(farX - nearX)), dy = double(float(farY - nearY)), dz = double(float(farZ - nearZ));
        const std::uint32_t code = hits[i].normal;
        const double ux = double(std::int32_t(code & 0xFFFFu)) / 65535.0 * 2.0 - 1.0;
        const double uy = double(std::int32_t(code >> 16)) / 65535.0 * 2.0 - 1.0;
        const double ax = std::fabs(ux), ay = std::fabs(uy);
        const double uz = 1.0 - ax - ay;
        const double foldX = (1.0 - ay) * (ux >= 0.0 ? 1.0 : -1.0), foldY = (1.0 - ax) * (uy >= 0.0 ? 1.0 : -1.0);
        const double fx = uz < 0.0 ? foldX : ux, fy = uz < 0.0 ? foldY : uy;
        const double inverse = 1.0 / std::sqrt(fx * fx + fy * fy + uz * uz);
        const double mx = fx * inverse, my = fy * inverse, mz = uz * inverse;
        const double facing = mx * dx + my * dy + mz * dz;
        const double sign = facing > 0.0 ? -1.0 : 1.0;
        const double t = double(hits[i].t);
        const double x = ox + dx * t, y = oy + dy * t, z = oz + dz * t;
        const double rx = x - ox, ry = y - oy, rz = z - oz;
        px[i] = x, py[i] = y, pz[i] = z;
        nx[i] = mx * sign, ny[i] = my * sign, nz[i] = mz * sign;
        distanceSquared[i] = rx * rx + ry * ry + rz * rz;
        const double position = std::max(std::max(std::fabs(x), std::fabs(y)), std::fabs(z));
        const double origin = std::max(std::max(std::fabs(ox), std::fabs(oy)), std::fabs(oz));
        magnitude[i] = std::max(position, origin);
        // Within 1e-9 of edge-on the exact test's rounding might turn the normal the other way.
        const double length = std::fabs(dx) + std::fabs(dy) + std::fabs(dz);
        uncertain[i] = std::fabs(facing) > 1e-9 * length ? 0 : 1;
    }
}

}  // namespace

void RowSurfaces::compute(const LineHit* hits, const RayCamera::Row& row, const GridColumns& columns, const LineFeatures& features) {
    const int width = int(px_.size());
    int first = 0, last = width - 1;  // only the span with hits: a row of background costs nothing
    while (first < width && hits[first].object == kNoHit) ++first;
    while (last >= first && hits[last].object == kNoHit) --last;
    computeSpan(hits, row, columns, first, last,
                {px_.data(), py_.data(), pz_.data(), nx_.data(), ny_.data(), nz_.data(), distanceSquared_.data(), magnitude_.data(),
                 uncertain_.data()});
    if (!features.anyMaterialSlots()) return;  // every point's slot is 0, as the arrays start
    for (int i = first; i <= last; ++i)
        material_[std::size_t(i)] = hits[i].object == kNoHit ? 0u : features.material(hits[i].object, hits[i].primitive);
}

bool RowSurfaces::mayHaveLine(int i, const RowSurfaces& other, int k, std::uint32_t object, const LineFeatures& features) const {
    const std::size_t a = std::size_t(i), b = std::size_t(k);
    if (uncertain_[a] || other.uncertain_[b] || material_[a] != other.material_[b]) return true;
    // Written so that a NaN anywhere answers "maybe".
    const double cosCrease = features.creaseCosine(object);
    const double facesAgree = nx_[a] * other.nx_[b] + ny_[a] * other.ny_[b] + nz_[a] * other.nz_[b];
    if (!(facesAgree >= cosCrease + 1e-9)) return true;
    const double ex = other.px_[b] - px_[a], ey = other.py_[b] - py_[a], ez = other.pz_[b] - pz_[a];
    const double offA = std::fabs(ex * nx_[a] + ey * ny_[a] + ez * nz_[a]);
    const double offB = std::fabs(ex * other.nx_[b] + ey * other.ny_[b] + ez * other.nz_[b]);
    const double slack = 1e-12 * (magnitude_[a] + other.magnitude_[b]);
    const double off = std::max(offA, offB) + slack;
    const double threshold = features.objectDepthThreshold(object);
    const double limit = threshold * threshold * std::min(distanceSquared_[a], other.distanceSquared_[b]) * (1.0 - 1e-6);
    return !(off * off < limit);
}

}  // namespace celray
