// The lane kernels' source, included once per instruction set by lane_kernels.cpp inside a
// namespace of its own and under a `#pragma GCC target`, so every function here, the small lane
// helpers included, is compiled for that set. (GCC lowers vector comparisons of a function to its
// own instruction set before inlining, so helpers compiled once for the baseline would drag scalar
// code into the AVX-512 variant.) No include guard: it is meant to be included several times.
//
// Sixteen lanes are one value through the GCC/Clang vector extension: +, -, *, / and comparisons
// act lane by lane with the IEEE rounding of the scalar operation, so each lane computes exactly
// what the scalar code computes.

#include "tracer/embree/kernel/lane_vector.inc"
#define CELRAY_SHADE CELRAY_LANE
#include "toon/shading/shade_point.inc"
#undef CELRAY_SHADE

int unproject(const RayBlock& b, RTCRayHit16& packet, int* valid) {
    // Exactly the double operations of PrimaryRayGrid::ray, sixteen lanes at a time.
    const glm::dvec4 kn = b.nearConstant, kf = b.farConstant;
    const Double x = byColumn(b.column[0]) + byRow(b.row[0]);
    const Double y = byColumn(b.column[1]) + byRow(b.row[1]);
    const Double z = byColumn(b.column[2]) + byRow(b.row[2]);
    const Double w = byColumn(b.column[3]) + byRow(b.row[3]);
    const Double nw = w + kn.w, fw = w + kf.w;
    const Double nx = (x + kn.x) / nw, ny = (y + kn.y) / nw, nz = (z + kn.z) / nw;
    const Double fx = (x + kf.x) / fw, fy = (y + kf.y) / fw, fz = (z + kf.z) / fw;
    RTCRay16& r = packet.ray;
    store(r.org_x, toFloat(nx));
    store(r.org_y, toFloat(ny));
    store(r.org_z, toFloat(nz));
    store(r.dir_x, toFloat(fx - nx));
    store(r.dir_y, toFloat(fy - ny));
    store(r.dir_z, toFloat(fz - nz));
    const Int laneColumn = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3};
    const Int laneRow = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3};
    const Int inside = (laneColumn >= b.firstColumn) & (laneColumn < b.columns) & (laneRow < b.rows);
    const Float inf = splat(std::numeric_limits<float>::infinity());
    store(r.tnear, splat(0.0f));
    store(r.tfar, select(inside, splat(1.0f), -inf));
    store(r.time, splat(0.0f));
    store(valid, inside);
    const Int none = Int{} - 1;  // RTC_INVALID_GEOMETRY_ID in every lane
    const Int lane = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    store(reinterpret_cast<int*>(r.mask), none);
    store(reinterpret_cast<int*>(r.id), lane);
    store(reinterpret_cast<int*>(r.flags), Int{});
    store(reinterpret_cast<int*>(packet.hit.geomID), none);
    store(reinterpret_cast<int*>(packet.hit.primID), none);
    store(reinterpret_cast<int*>(packet.hit.instID[0]), none);
    int live = 0;
    for (int i = 0; i < kShadeLanes; ++i) live -= inside[i];
    return live;
}

void shade(const ShadingConstants& c, const PacketHits& hits, const GatheredLanes& g, PacketSurface& out) {
    const Int hit = load(hits.hit) != 0;
    const Float zero = splat(0.0f);

    // The interpolated vertex normal (1 - u - v) * n0 + u * n1 + v * n2, as glm evaluates it.
    Float u, v, nv[9];
    if (g.vertices) {
        const float* base = reinterpret_cast<const float*>(g.shared->normals);
        const Int corner[3] = {load(reinterpret_cast<const int*>(g.vertices->x)) * 3,
                               load(reinterpret_cast<const int*>(g.vertices->y)) * 3,
                               load(reinterpret_cast<const int*>(g.vertices->z)) * 3};
        for (int vertex = 0; vertex < 3; ++vertex)
            for (int k = 0; k < 3; ++k) nv[3 * vertex + k] = gatherLanes(base, corner[vertex] + k, hit);
        u = select(hit, load(hits.u), zero);
        v = select(hit, load(hits.v), zero);
    } else {
        for (int k = 0; k < 9; ++k) nv[k] = load(g.normals[k]);
        u = load(g.u);
        v = load(g.v);
    }
    const Xyz<Float> interpolated = interpolatedNormal(u, v, nv);

    // fragNormal = normalMatrix * n, as glm: m[0][r] * x + m[1][r] * y + m[2][r] * z. A packet on
    // one object broadcasts its matrix, and on one material that material; a mixed one gathered
    // them per lane.
    Float m[9];
    if (g.shared) {
        for (int col = 0; col < 3; ++col)
            for (int row = 0; row < 3; ++row) m[3 * col + row] = splat(g.shared->normalMatrix[col][row]);
    } else {
        for (int k = 0; k < 9; ++k) m[k] = load(g.m[k]);
    }
    if (g.material) {
        const Material& material = *g.material;
        store(out.ambientR, splat(material.ambientColor.r));
        store(out.ambientG, splat(material.ambientColor.g));
        store(out.ambientB, splat(material.ambientColor.b));
        store(out.diffuseR, splat(material.diffuseColor.r));
        store(out.diffuseG, splat(material.diffuseColor.g));
        store(out.diffuseB, splat(material.diffuseColor.b));
        store(out.shininess, splat(material.shininess));
    }
    const Xyz<Float> normalView = normalToView(m, interpolated);

    // The hit point and fragPosition; then the stage every path shares (shade_geometry.inc).
    const Float t = select(hit, load(hits.t), zero);
    const Xyz<Float> world =
        pointOnRay<Float>({load(hits.orgX), load(hits.orgY), load(hits.orgZ)}, t, {load(hits.dirX), load(hits.dirY), load(hits.dirZ)});
    const Xyz<Float> p = pointToView<Float>(c.view, world);
    // The flat-triangle bound of the N.V line and the rim, for the presets that have it.
    const Int spared = c.toon.grazingFlat ? Int{} : hit & flatTriangle<Float, Int>(nv);
    LitPoint<Float, Int> lit;
    if (hits.secondary) {
        // Back along the ray, turned into view space as a normal is by the view's rotation.
        const Xyz<Float> back = {-load(hits.dirX), -load(hits.dirY), -load(hits.dirZ)};
        const glm::mat4& V = c.view;
        const Xyz<Float> e = {V[0][0] * back.x + V[1][0] * back.y + V[2][0] * back.z, V[0][1] * back.x + V[1][1] * back.y + V[2][1] * back.z,
                              V[0][2] * back.x + V[1][2] * back.y + V[2][2] * back.z};
        lit = litPointSeenFrom<Float, Int>(c.lightView, c.toon.lighting, c.key, c.toon.silhouetteThreshold, normalView, p, spared,
                                           normalizeOrZero(e.x, e.y, e.z));
    } else {
        lit = litPoint<Float, Int>(c.lightView, c.toon.lighting, c.key, c.toon.silhouetteThreshold, normalView, p, spared, c.parallelView);
    }
    const Xyz<Float>& n = lit.normal;
    const Xyz<Float>& l = lit.light;
    const Float wx = world.x, wy = world.y, wz = world.z, px = p.x, py = p.y, pz = p.z;
    const Float intensity = lit.intensity, facing = lit.facing;

    store(out.normalX, select(hit, n.x, zero));
    store(out.normalY, select(hit, n.y, zero));
    store(out.normalZ, select(hit, n.z, zero));
    store(out.worldX, select(hit, wx, zero));
    store(out.worldY, select(hit, wy, zero));
    store(out.worldZ, select(hit, wz, zero));
    store(out.viewX, select(hit, px, zero));
    store(out.viewY, select(hit, py, zero));
    store(out.viewZ, select(hit, pz, zero));
    store(out.lightX, l.x);
    store(out.lightY, l.y);
    store(out.lightZ, l.z);
    store(out.intensity, select(hit, intensity, zero));
    store(out.facing, select(hit, facing, zero));
    store(out.silhouette, hit & lit.silhouette);
    store(out.spared, lit.spared);
}

void color(const ShadingConstants& c, const PacketSurface& s, const int* shadowed, PacketColor& out) {
    const Float zero = splat(0.0f);
    ShadeInput<Float, Int> in;
    in.shadowed = load(shadowed) != 0;
    in.intensity = select(in.shadowed, zero, load(s.intensity));
    in.facing = load(s.facing);
    in.silhouette = load(s.silhouette) != 0;
    in.spared = load(s.spared) != 0;
    in.ambient = {load(s.ambientR), load(s.ambientG), load(s.ambientB)};
    in.diffuse = {load(s.diffuseR), load(s.diffuseG), load(s.diffuseB)};
    in.shininess = load(s.shininess);
    // Every lane's intensity lies in [0, 1] (a ramp's texel index stays inside it): all are read.
    const Rgb<Float> rgb = shadePoint(c.toon, c.lightColor, in, Int{} - 1);
    store(out.r, rgb.r);
    store(out.g, rgb.g);
    store(out.b, rgb.b);
    store(out.intensity, in.intensity);
}

void accumulate(const PacketColor& color, const int* hit, const glm::vec4& background, bool clamp, float weight,
                bool first, PacketPixels& pixels) {
    const Int on = load(hit) != 0;
    Float r = select(on, load(color.r), splat(background.r));
    Float g = select(on, load(color.g), splat(background.g));
    Float b = select(on, load(color.b), splat(background.b));
    Float a = select(on, splat(1.0f), splat(background.a));
    if (clamp) {
        r = clampUnitStd(r);
        g = clampUnitStd(g);
        b = clampUnitStd(b);
        a = clampUnitStd(a);
    }
    // The first sample adds to +0, as the scalar accumulator starting at vec4(0) does.
    const Float zero = splat(0.0f);
    store(pixels.r, (first ? zero : load(pixels.r)) + r * weight);
    store(pixels.g, (first ? zero : load(pixels.g)) + g * weight);
    store(pixels.b, (first ? zero : load(pixels.b)) + b * weight);
    store(pixels.a, (first ? zero : load(pixels.a)) + a * weight);
}

int hitMask(const int* valid, const unsigned* geomID, int* hit) {
    Int id;
    std::memcpy(&id, geomID, sizeof id);
    const Int mask = (load(valid) != 0) & (id != -1);  // RTC_INVALID_GEOMETRY_ID is all ones
    store(hit, mask);
    return anyLane(mask);
}

// Lane shuffles: pure data movement, no arithmetic.
#if defined(__clang__)
#define CELRAY_SHUFFLE(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define CELRAY_SHUFFLE(a, b, ...) __builtin_shuffle(a, b, Int{__VA_ARGS__})
#endif

// A full block row, four RGBA pixels, goes to memory with streaming stores: the framebuffer is
// written once and read by nobody during the render, so there is no point in reading its lines
// into the cache first (write-allocate doubles the traffic) or in evicting BVH nodes for it.
CELRAY_LANE void streamRow(float* to, const Float& row) {
#if CELRAY_STREAM_BYTES == 64
    if ((reinterpret_cast<std::uintptr_t>(to) & 63) == 0) {
        _mm512_stream_ps(to, reinterpret_cast<const __m512&>(row));
        return;
    }
#elif CELRAY_STREAM_BYTES == 32
    if ((reinterpret_cast<std::uintptr_t>(to) & 31) == 0) {
        _mm256_stream_ps(to, _mm256_loadu_ps(reinterpret_cast<const float*>(&row)));
        _mm256_stream_ps(to + 8, _mm256_loadu_ps(reinterpret_cast<const float*>(&row) + 8));
        return;
    }
#endif
#if CELRAY_STREAM_BYTES >= 16
    for (int q = 0; q < 4; ++q) _mm_stream_ps(to + 4 * q, _mm_loadu_ps(reinterpret_cast<const float*>(&row) + 4 * q));
#else
    std::memcpy(to, &row, sizeof row);
#endif
}

void storePixels(const PacketPixels& pixels, glm::vec4* const* rows, int first, int count, int rowCount) {
    const Float r = load(pixels.r), g = load(pixels.g), b = load(pixels.b), a = load(pixels.a);
    // Interleave to r0 g0 r1 g1 ... and b0 a0 b1 a1 ..., then pairs of those to r g b a per pixel.
    const Float rgLow = CELRAY_SHUFFLE(r, g, 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
    const Float rgHigh = CELRAY_SHUFFLE(r, g, 8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
    const Float baLow = CELRAY_SHUFFLE(b, a, 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
    const Float baHigh = CELRAY_SHUFFLE(b, a, 8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
    const Float block[4] = {
        CELRAY_SHUFFLE(rgLow, baLow, 0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23),
        CELRAY_SHUFFLE(rgLow, baLow, 8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30, 31),
        CELRAY_SHUFFLE(rgHigh, baHigh, 0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23),
        CELRAY_SHUFFLE(rgHigh, baHigh, 8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30, 31),
    };
    for (int row = 0; row < rowCount && row < 4; ++row) {
        if (first == 0 && count == 4) {
            streamRow(reinterpret_cast<float*>(rows[row]), block[row]);
        } else {  // a block over the image's left or right edge
            std::memcpy(rows[row], reinterpret_cast<const glm::vec4*>(&block[row]) + first, std::size_t(count) * sizeof(glm::vec4));
        }
    }
}

void fillPixels(const glm::vec4& value, glm::vec4* const* rows, int first, int count, int rowCount) {
    const glm::vec4 four[4] = {value, value, value, value};
    Float row;
    std::memcpy(&row, four, sizeof row);
    for (int r = 0; r < rowCount && r < 4; ++r) {
        if (first == 0 && count == 4) {
            streamRow(reinterpret_cast<float*>(rows[r]), row);
        } else {
            std::memcpy(rows[r], four, std::size_t(count) * sizeof(glm::vec4));
        }
    }
}

#undef CELRAY_SHUFFLE

// The one offset rule of every shadow ray, the key light's and the fill lights': the hit point
// moved by epsilon along the unit geometric normal, to the side the ray leaves towards, an amount
// that scales with the scene so it stays above float rounding of the hit point. Embree's Ng is
// cross(e1, e0), unnormalised: its squared length overflows float for edges above about 4e9 (and
// underflows below about 1e-10), which left the offset zero and the ground shadowing itself. Such
// lanes are scaled by their largest component first; others keep the exact expression they always
// had (the goldens' shadows depend on it); a zero Ng (no triangle has one) offsets along +z.
CELRAY_LANE Vec3Lanes shadowOrigin(Int wanted, const RTCHit16& h, Float wx, Float wy, Float wz, const Vec3Lanes& d, float epsilon) {
    const Float zero = splat(0.0f), one = splat(1.0f);
    Float gx = select(wanted, load(h.Ng_x), zero), gy = select(wanted, load(h.Ng_y), zero), gz = select(wanted, load(h.Ng_z), one);
    const Float ax = select(gx < 0.0f, -gx, gx), ay = select(gy < 0.0f, -gy, gy), az = select(gz < 0.0f, -gz, gz);
    const Float largest = select(ax > ay, select(ax > az, ax, az), select(ay > az, ay, az));
    const Int flat = largest == 0.0f;
    gz = select(flat, one, gz);
    const Int rescale = (largest > 0x1p40f) | ((largest < 0x1p-40f) & ~flat);
    if (anyLane(rescale & wanted)) {
        const Float scale = select(rescale, one / largest, one);
        gx = gx * scale, gy = gy * scale, gz = gz * scale;
    }
    const Vec3Lanes n = glmNormalize(gx, gy, gz);
    const Float side = select(n.x * d.x + n.y * d.y + n.z * d.z >= 0.0f, one, -one);
    const Float offset = side * epsilon;
    return {wx + n.x * offset, wy + n.y * offset, wz + n.z * offset};
}

// The rays of the lanes in `wanted` from origin o along d up to tfar; the other lanes inactive.
CELRAY_LANE int storeShadowRays(Int wanted, const Vec3Lanes& o, const Vec3Lanes& d, Float tfar, RTCRay16& ray, int* need) {
    const Float zero = splat(0.0f), one = splat(1.0f);
    const Float inf = splat(std::numeric_limits<float>::infinity());
    store(ray.org_x, select(wanted, o.x, zero));
    store(ray.org_y, select(wanted, o.y, zero));
    store(ray.org_z, select(wanted, o.z, zero));
    store(ray.dir_x, select(wanted, d.x, zero));
    store(ray.dir_y, select(wanted, d.y, zero));
    store(ray.dir_z, select(wanted, d.z, one));
    store(ray.tnear, zero);
    store(ray.tfar, select(wanted, tfar, -inf));
    store(ray.time, zero);
    store(need, wanted);
    int active = 0;
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        ray.mask[lane] = 0xFFFFFFFFu;
        ray.id[lane] = unsigned(lane);
        ray.flags[lane] = 0;
        active += wanted[lane] != 0;
    }
    return active;
}

// Shadow rays for the lanes whose look a blocked light would change: hit, lit and not on the line.
int shadowRays(const ShadowSetup& setup, const PacketSurface& s, const int* hit, const RTCHit16& h, RTCRay16& ray,
               int* need) {
    const Int wanted = (load(hit) != 0) & (load(s.silhouette) == 0) & (load(s.intensity) > 0.0f);
    if (!anyLane(wanted)) return 0;
    const Float wx = load(s.worldX), wy = load(s.worldY), wz = load(s.worldZ);
    Vec3Lanes d{splat(setup.fixedDirection.x), splat(setup.fixedDirection.y), splat(setup.fixedDirection.z)};
    Float tfar = splat(std::numeric_limits<float>::infinity());
    if (setup.towardsPoint) {
        // normalize(viewToWorld * toLightView), mat3 * vec3 as glm evaluates it.
        const glm::mat3& M = setup.viewToWorld;
        const Float lx = load(s.lightX), ly = load(s.lightY), lz = load(s.lightZ);
        d = glmNormalize(M[0][0] * lx + M[1][0] * ly + M[2][0] * lz, M[0][1] * lx + M[1][1] * ly + M[2][1] * lz,
                         M[0][2] * lx + M[1][2] * ly + M[2][2] * lz);
        // A segment to the light, length(light - P) shortened a little: occluders beyond the light
        // cast no shadow.
        const glm::vec3 L = setup.lightWorld;
        const Float ex = L.x - wx, ey = L.y - wy, ez = L.z - wz;
        tfar = sqrtLanes(ex * ex + ey * ey + ez * ez) * (1.0f - 1e-4f);
    }
    return storeShadowRays(wanted, shadowOrigin(wanted, h, wx, wy, wz, d, setup.epsilon), d, tfar, ray, need);
}

// A fill light's shadow rays for the lanes in need: towards its world position (a segment, as the
// key light's) or along its fixed direction.
int fillShadowRays(const ShadowSetup& setup, const PacketSurface& s, const int* need, const RTCHit16& h, RTCRay16& ray) {
    const Int wanted = load(need) != 0;
    const Float wx = load(s.worldX), wy = load(s.worldY), wz = load(s.worldZ);
    Vec3Lanes d{splat(setup.fixedDirection.x), splat(setup.fixedDirection.y), splat(setup.fixedDirection.z)};
    Float tfar = splat(std::numeric_limits<float>::infinity());
    if (setup.towardsPoint) {
        const glm::vec3 L = setup.lightWorld;
        const Float ex = L.x - wx, ey = L.y - wy, ez = L.z - wz;
        const Float length = sqrtLanes(ex * ex + ey * ey + ez * ez);
        const Int away = length > 0.0f;
        const Float safe = select(away, length, splat(1.0f));
        d = {select(away, ex / safe, splat(0.0f)), select(away, ey / safe, splat(0.0f)), select(away, ez / safe, splat(1.0f))};
        tfar = length * (1.0f - 1e-4f);
    }
    alignas(64) int unused[kShadeLanes];
    return storeShadowRays(wanted, shadowOrigin(wanted, h, wx, wy, wz, d, setup.epsilon), d, tfar, ray, unused);
}

// weight = a fill light's step * cone (shade_point.inc's fillWeight) in the lanes `on`, else 0.
void fillWeights(const LightView& light, float bandThreshold, const PacketSurface& s, const int* on, float* weight) {
    const Float w = fillWeight(light, load(s.normalX), load(s.normalY), load(s.normalZ), load(s.viewX), load(s.viewY), load(s.viewZ),
                               bandThreshold);
    store(weight, select(load(on) != 0, w, splat(0.0f)));
}

// colour += diffuse * radiance * weight where the weight is positive (shade_geometry.inc's withFillTerm).
void addFill(const LightView& light, const PacketSurface& s, const float* weight, PacketColor& out) {
    const Rgb<Float> sum = withFillTerm<Float>({load(out.r), load(out.g), load(out.b)}, {load(s.diffuseR), load(s.diffuseG), load(s.diffuseB)},
                                               light.radiance, load(weight));
    store(out.r, sum.r);
    store(out.g, sum.g);
    store(out.b, sum.b);
}

#undef CELRAY_LANE
