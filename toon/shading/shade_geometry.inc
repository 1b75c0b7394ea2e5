// The geometry stage of the one shading source, included at the end of shade_point.inc (and so
// compiled for float and for each instruction set's lanes alike): what a visible point's colour
// needs to know, from the triangle's vertex normals, the hit and the camera. Each step is the
// float operations glm performs for the vertex shader's expression, in glm's order, so the scalar
// instantiation gives the bits of the straightforward glm code (tests/tracer's packet test holds
// both to it) and every lane those of the scalar instantiation. No include guard, as its includer.

template <class F>
struct Xyz {
    F x, y, z;
};

// GLSL's normalize of a zero vector is undefined; zero for a zero or non-finite length keeps the
// result finite, so the point lands in the silhouette branch instead of poisoning a float image
// with NaN. v / sqrt(dot(v, v)), the division in every lane and the result selected afterwards.
template <class F>
CELRAY_SHADE Xyz<F> normalizeOrZero(F x, F y, F z) {
    const F len2 = x * x + y * y + z * z;
    const auto ok = (len2 > 0.0f) & (len2 <= FLT_MAX);
    const F len = sqrtLanes(select(ok, len2, splat(1.0f)));
    const F zero = splat(0.0f);
    return {select(ok, x / len, zero), select(ok, y / len, zero), select(ok, z / len, zero)};
}

template <class F>
CELRAY_SHADE F dotXyz(const Xyz<F>& a, const Xyz<F>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

// (1 - u - v) * n0 + u * n1 + v * n2; n holds n0, n1, n2, three components each.
template <class F>
CELRAY_SHADE Xyz<F> interpolatedNormal(F u, F v, const F* n) {
    const F w = 1.0f - u - v;
    return {w * n[0] + u * n[3] + v * n[6], w * n[1] + u * n[4] + v * n[7], w * n[2] + u * n[5] + v * n[8]};
}

// fragNormal = normalMatrix * n: m[0][r] * x + m[1][r] * y + m[2][r] * z; m column by column.
template <class F>
CELRAY_SHADE Xyz<F> normalToView(const F* m, const Xyz<F>& g) {
    return {m[0] * g.x + m[3] * g.y + m[6] * g.z, m[1] * g.x + m[4] * g.y + m[7] * g.z, m[2] * g.x + m[5] * g.y + m[8] * g.z};
}

// The hit point origin + t * direction.
template <class F>
CELRAY_SHADE Xyz<F> pointOnRay(const Xyz<F>& origin, F t, const Xyz<F>& direction) {
    return {origin.x + t * direction.x, origin.y + t * direction.y, origin.z + t * direction.z};
}

// fragPosition = view * vec4(p, 1): (V[0] * x + V[1] * y) + (V[2] * z + V[3]).
template <class F>
CELRAY_SHADE Xyz<F> pointToView(const glm::mat4& V, const Xyz<F>& p) {
    return {(V[0][0] * p.x + V[1][0] * p.y) + (V[2][0] * p.z + V[3][0]), (V[0][1] * p.x + V[1][1] * p.y) + (V[2][1] * p.z + V[3][1]),
            (V[0][2] * p.x + V[1][2] * p.y) + (V[2][2] * p.z + V[3][2])};
}

// lightDirectionView: towards a point light from the point, or the one direction of a light at
// infinity (w = 0) and of the seed's lighting.
template <class F>
CELRAY_SHADE Xyz<F> towardsKeyLight(const glm::vec4& lightView, LightingMode lighting, const Xyz<F>& p) {
    const glm::vec3 light(lightView);
    if (lighting == LightingMode::Point && lightView.w != 0.0f) return normalizeOrZero(light.x - p.x, light.y - p.y, light.z - p.z);
    return normalizeOrZero(splat(light.x), splat(light.y), splat(light.z));
}

// Whether a triangle's shading is flat: its three vertex normals (n as in interpolatedNormal)
// are parallel, so the interpolated normal is the same over the whole triangle and no smooth
// surface turns away under it. At such a point a low N.V is the face's own grazing angle, not a
// silhouette the shading approximates: the presets that bound the N.V line and the rim to curved
// surfaces (ToonPreset::grazingFlat false) leave it alone. dot(a, b)^2 >= (1 - 1e-6) |a|^2 |b|^2,
// with a positive dot: within about 0.06 degrees, wide enough for the rounding of a loader's
// normalised normals and narrow enough that a million-triangle smooth mesh still curves.
template <class F, class M>
CELRAY_SHADE M flatTriangle(const F* n) {
    const F a2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const F b2 = n[3] * n[3] + n[4] * n[4] + n[5] * n[5];
    const F c2 = n[6] * n[6] + n[7] * n[7] + n[8] * n[8];
    const F ab = n[0] * n[3] + n[1] * n[4] + n[2] * n[5];
    const F ac = n[0] * n[6] + n[1] * n[7] + n[2] * n[8];
    constexpr float kParallel = 1.0f - 1e-6f;
    return M((ab > 0.0f) & (ac > 0.0f) & (ab * ab >= kParallel * a2 * b2) & (ac * ac >= kParallel * a2 * c2));
}

// A visible point's inputs to the colour before the shadow test: the unit normal, the direction
// to the key light, the key's band intensity max(0, N.L) scaled by its intensity and cone, the
// silhouette test's max(0, N.V) and the test itself (the N.V line covers the point). spared: the
// lanes on a flat triangle where the preset bounds the N.V line and the rim (flatTriangle); the
// N.V line is already left off there, the rim reads it.
template <class F, class M>
struct LitPoint {
    Xyz<F> normal, light;
    F intensity, facing;
    M silhouette, spared;
};

// The same point seen along a unit direction toEye (view space) rather than from the camera: a
// point a mirror or a glass shows is seen back along the ray that met it.
template <class F, class M>
CELRAY_SHADE LitPoint<F, M> litPointSeenFrom(const glm::vec4& lightView, LightingMode lighting, const LightView& key, float silhouetteCutoff,
                                             const Xyz<F>& normalView, const Xyz<F>& p, M spared, const Xyz<F>& toEye) {
    LitPoint<F, M> out;
    out.spared = spared;
    out.normal = normalizeOrZero(normalView.x, normalView.y, normalView.z);
    out.light = towardsKeyLight(lightView, lighting, p);
    out.intensity = keyLightScaled(key, positivePart(dotXyz(out.normal, out.light)), p.x, p.y, p.z);
    out.facing = positivePart(dotXyz(out.normal, toEye));
    out.silhouette = (out.facing <= silhouetteCutoff) & maskNot(spared);
    return out;
}

template <class F, class M>
CELRAY_SHADE LitPoint<F, M> litPoint(const glm::vec4& lightView, LightingMode lighting, const LightView& key, float silhouetteCutoff,
                                      const Xyz<F>& normalView, const Xyz<F>& p, M spared, bool parallelView) {
    // Towards the eye: -fragPosition under a perspective camera (the seed's formula); under a
    // parallel one the eye lies at infinity along view space's +z, the same direction everywhere.
    const Xyz<F> toEye = parallelView ? Xyz<F>{splat(0.0f), splat(0.0f), splat(1.0f)} : normalizeOrZero(-p.x, -p.y, -p.z);
    return litPointSeenFrom<F, M>(lightView, lighting, key, silhouetteCutoff, normalView, p, spared, toEye);
}

// colour + diffuse * radiance * weight where the weight is positive: one fill light's term
// (fill_light.hpp), added after the key light's colour, fill lights in list order.
template <class F>
CELRAY_SHADE Rgb<F> withFillTerm(const Rgb<F>& colour, const Rgb<F>& diffuse, const glm::vec3& radiance, F weight) {
    const auto adds = weight > 0.0f;
    return {select(adds, colour.r + diffuse.r * radiance.r * weight, colour.r), select(adds, colour.g + diffuse.g * radiance.g * weight, colour.g),
            select(adds, colour.b + diffuse.b * radiance.b * weight, colour.b)};
}
