// The one source of what a visible point's colour is: the key light's band intensity (intensity,
// spot cone), the seed's bands, the general model (bands, ramp, softness, shadow colour,
// highlight, rim) and the fill lights' weights. It is written once over an abstract value type F
// (one float, or one lane vector of floats) and its mask type M, and compiled twice over:
// shade_point.hpp includes it for F = float, the scalar reference that passes, compare and Python
// call; the tracer's lane kernels include it inside each instruction set's namespace for their
// sixteen-lane vectors, so every variant is this code compiled for that set (and not a baseline
// copy inlined into it). Every value is computed in every lane and the branches become select(),
// which rounds nothing: a lane computes exactly the float operations, in exactly the order, of the
// scalar instantiation, so the two agree bit for bit.
//
// What the includer provides, for its F and M (the scalar versions are in shade_point.hpp):
//   F splat(float)                  every lane the value
//   F select(M, F, F)               mask ? a : b lane by lane
//   F sqrtLanes(F)                  correctly rounded square root
//   F floorLanes(F)                 std::floor
//   F powLanes(F, float)            std::pow, lane by lane
//   F gatherAt(const float*, F, M)  base[index] where the mask is set (index holds small integers)
//   M maskNot(M)
// and F's + - * / and comparisons with F and with float (comparisons give M; M's & and |).
// Nothing here may name a tracer type: the layer below the tracer owns the look.
// No include guard: it is included once per instruction set. CELRAY_SHADE is how its functions
// are declared (the lane kernels force them inline, so no vector crosses a call).
#ifndef CELRAY_SHADE
#define CELRAY_SHADE inline
#endif

template <class F>
struct Rgb {
    F r, g, b;
};

template <class F>
CELRAY_SHADE Rgb<F> rgbOf(const glm::vec3& c) {
    return {splat(c.r), splat(c.g), splat(c.b)};
}

// GLSL's mix, written out: a * (1 - t) + b * t.
template <class F>
CELRAY_SHADE Rgb<F> blendRgb(const Rgb<F>& a, const Rgb<F>& b, F t) {
    const F s = 1.0f - t;
    return {a.r * s + b.r * t, a.g * s + b.g * t, a.b * s + b.b * t};
}

template <class F, class M>
CELRAY_SHADE Rgb<F> selectRgb(M mask, const Rgb<F>& a, const Rgb<F>& b) {
    return {select(mask, a.r, b.r), select(mask, a.g, b.g), select(mask, a.b, b.b)};
}

// std::fmax(0.0f, x): NaN and -0 both give +0.
template <class F>
CELRAY_SHADE F positivePart(F x) {
    return select(x > 0.0f, x, splat(0.0f));
}

// glm::clamp(x, 0, 1) (and std::min(std::max(x, 0), 1)): max(a, b) = a < b ? b : a, min(a, b) = b < a ? b : a.
template <class F>
CELRAY_SHADE F clampUnitStd(F x) {
    const F low = select(x < 0.0f, splat(0.0f), x);
    return select(1.0f < low, splat(1.0f), low);
}

// GLSL's smoothstep: t = clamp((x - e0) / (e1 - e0), 0, 1), t * t * (3 - 2 * t).
template <class F>
CELRAY_SHADE F smoothstepLanes(float edge0, float edge1, F x) {
    F t = (x - edge0) / (edge1 - edge0);
    t = select(t > 0.0f, t, splat(0.0f));  // fmax(t, 0): NaN gives 0
    t = select(t < 1.0f, t, splat(1.0f));
    return t * t * (3.0f - 2.0f * t);
}

// smoothstep(cosOuter, cosInner, -dot(towards, direction)) for a unit `towards` (to the light).
template <class F>
CELRAY_SHADE F spotCone(F tx, F ty, F tz, const glm::vec3& direction, float cosOuter, float cosInner) {
    const F along = tx * direction.x + ty * direction.y + tz * direction.z;
    return smoothstepLanes(cosOuter, cosInner, -along);
}

// The key light's band intensity (key_light.hpp): I * intensity * cone, 0 at a spot's own position.
template <class F>
CELRAY_SHADE F keyLightScaled(const LightView& key, F intensity, F px, F py, F pz) {
    if (!key.scales) return intensity;
    F scaled = intensity * key.intensity;
    if (key.type == LightType::Spot) {
        const F dx = key.position.x - px, dy = key.position.y - py, dz = key.position.z - pz;
        const F len2 = dx * dx + dy * dy + dz * dz;
        const auto reaches = len2 > 0.0f;
        const F len = sqrtLanes(select(reaches, len2, splat(1.0f)));
        const F cone = spotCone(dx / len, dy / len, dz / len, key.direction, key.cosOuter, key.cosInner);
        scaled = select(reaches, scaled * cone, splat(0.0f));
    }
    return scaled;
}

// A fill light's step * cone (fill_light.hpp) at a point with unit normal n.
template <class F>
CELRAY_SHADE F fillWeight(const LightView& light, F nx, F ny, F nz, F px, F py, F pz, float bandThreshold) {
    F tx = splat(-light.direction.x), ty = splat(-light.direction.y), tz = splat(-light.direction.z);
    F reaches = splat(1.0f);
    if (light.type != LightType::Directional) {
        const F dx = light.position.x - px, dy = light.position.y - py, dz = light.position.z - pz;
        const F len2 = dx * dx + dy * dy + dz * dz;
        const auto ok = len2 > 0.0f;
        const F len = sqrtLanes(select(ok, len2, splat(1.0f)));
        tx = dx / len, ty = dy / len, tz = dz / len;
        reaches = select(ok, reaches, splat(0.0f));
    }
    F weight = smoothstepLanes(bandThreshold, bandThreshold + kFillStepWidth, nx * tx + ny * ty + nz * tz);
    if (light.type == LightType::Spot) weight = weight * spotCone(tx, ty, tz, light.direction, light.cosOuter, light.cosInner);
    return select(reaches > 0.0f, weight, splat(0.0f));
}

// One point's (or lanes') inputs to the colour, after the shadow test.
template <class F, class M>
struct ShadeInput {
    F intensity;  // the key light's band intensity, 0 when shadowed
    F facing;     // max(0, N.V)
    M shadowed;
    M silhouette;  // the seed's N.V line covers the point
    M spared;      // a flat triangle where the preset bounds the rim and the N.V line (LitPoint)
    Rgb<F> ambient, diffuse;  // the material's (diffuse already textured)
    F shininess;
};

// The seed's bands (toon_shading.cpp's shadeToon, the report's fragment shader): colour = ambient
// + diffuse * I; aux = colour, black on the line, times shininess in the highlight; the mid band
// is aux * mid, anything else aux * low (the seed's quirk: the highlight falls into the else).
template <class F, class M>
CELRAY_SHADE Rgb<F> seedColor(const ToonPreset& preset, const ShadeInput<F, M>& in) {
    const F zero = splat(0.0f);
    const F I = in.intensity;
    const F r = in.ambient.r + in.diffuse.r * I, g = in.ambient.g + in.diffuse.g * I, b = in.ambient.b + in.diffuse.b * I;
    F ar = select(in.silhouette, zero, r), ag = select(in.silhouette, zero, g), ab = select(in.silhouette, zero, b);
    const M bright = I > preset.highlightThreshold;
    ar = select(bright, ar * in.shininess, ar);
    ag = select(bright, ag * in.shininess, ag);
    ab = select(bright, ab * in.shininess, ab);
    const M mid = (I > preset.bandThreshold) & (I < preset.highlightThreshold);
    const F scale = select(mid, splat(preset.midScale), splat(preset.lowScale));
    return {ar * scale, ag * scale, ab * scale};
}

// The upper side's weight of an edge at `edge` blended over `width`: a step when the width is 0,
// else a linear ramp from edge - width/2 to edge + width/2.
template <class F>
CELRAY_SHADE F edgeWeight(F value, float edge, float width) {
    if (!(width > 0.0f)) return select(value > edge, splat(1.0f), splat(0.0f));
    const F t = (value - (edge - width * 0.5f)) / width;
    return clampUnitStd(t);
}

// The lowest band's colour is the shadow colour when one is set.
template <class F, class M>
CELRAY_SHADE Rgb<F> lowestColor(const ToonModel& model, const ShadeInput<F, M>& in, const Rgb<F>& own) {
    if (model.shadowMode == ShadowColorMode::Color) return rgbOf<F>(model.shadowColor);
    if (model.shadowMode == ShadowColorMode::Tint)
        return {in.diffuse.r * model.shadowColor.r, in.diffuse.g * model.shadowColor.g, in.diffuse.b * model.shadowColor.b};
    return own;
}

template <class F, class M>
CELRAY_SHADE Rgb<F> bandColor(const ToonModel& model, const ShadeInput<F, M>& in, const glm::vec3& light, std::size_t k) {
    const ToonModelBand& band = model.bands[k];
    const Rgb<F> own = band.hasColor ? rgbOf<F>(band.color)
                                     : Rgb<F>{in.ambient.r + in.diffuse.r * band.level, in.ambient.g + in.diffuse.g * band.level,
                                              in.ambient.b + in.diffuse.b * band.level};
    if (k == 0) return lowestColor(model, in, own);
    return {own.r * light.r, own.g * light.g, own.b * light.b};  // the light's colour on the lit bands
}

// The bands with their softness: flat inside a band, a linear blend across an edge. Every band's
// colour is computed and each lane keeps its own band's, its neighbours' and their edges.
template <class F, class M>
CELRAY_SHADE Rgb<F> bandsColor(const ToonModel& model, const ShadeInput<F, M>& in, const glm::vec3& light) {
    const std::size_t n = model.bands.size();
    F b = splat(0.0f);  // the band index, a small integer held as float
    for (std::size_t i = 1; i < n; ++i) b = select(in.intensity > model.bands[i].above, splat(float(i)), b);
    const Rgb<F> zero{splat(0.0f), splat(0.0f), splat(0.0f)};
    Rgb<F> own = zero, below = zero, above = zero;
    F edgeOwn = splat(0.0f), edgeNext = splat(0.0f);
    for (std::size_t k = 0; k < n; ++k) {
        const Rgb<F> c = bandColor(model, in, light, k);
        const M isOwn = b == float(k);
        own = selectRgb(isOwn, c, own);
        edgeOwn = select(isOwn, splat(model.bands[k].above), edgeOwn);
        if (k + 1 < n) below = selectRgb(b == float(k + 1), c, below);
        if (k >= 1) {
            const M isNext = b == float(k - 1);
            above = selectRgb(isNext, c, above);
            edgeNext = select(isNext, splat(model.bands[k].above), edgeNext);
        }
    }
    const float w = model.softness;
    if (!(w > 0.0f)) return own;
    const float half = w * 0.5f;
    // edgeWeight's ramp for each lane's own edge (the one below it) and the next one above.
    const F lowT = clampUnitStd((in.intensity - (edgeOwn - half)) / w);
    const F highT = clampUnitStd((in.intensity - (edgeNext - half)) / w);
    const M nearLow = (b >= 1.0f) & (in.intensity < edgeOwn + half);
    const M nearHigh = (b + 1.0f < float(n)) & (in.intensity > edgeNext - half);
    const Rgb<F> up = selectRgb(nearHigh, blendRgb(own, above, highT), own);
    return selectRgb(nearLow, blendRgb(below, own, lowT), up);
}

template <class F, class M>
CELRAY_SHADE Rgb<F> rampColor(const ToonModel& model, const ShadeInput<F, M>& in, M lanes) {
    const int n = int(model.ramp.size());
    const float* texels = &model.ramp[0].x;
    Rgb<F> level;
    if (n == 1) {
        level = rgbOf<F>(model.ramp[0]);
    } else {
        const F x = clampUnitStd(in.intensity) * float(n - 1);
        const F fl = floorLanes(x);
        const F i = select(fl < float(n - 2), fl, splat(float(n - 2)));  // std::min(floor, n - 2)
        const F t = x - i;
        const F at = i * 3.0f;
        const Rgb<F> lo{gatherAt(texels, at, lanes), gatherAt(texels, at + 1.0f, lanes), gatherAt(texels, at + 2.0f, lanes)};
        const Rgb<F> hi{gatherAt(texels, at + 3.0f, lanes), gatherAt(texels, at + 4.0f, lanes), gatherAt(texels, at + 5.0f, lanes)};
        level = blendRgb(lo, hi, t);
    }
    return {in.ambient.r + in.diffuse.r * level.r, in.ambient.g + in.diffuse.g * level.g, in.ambient.b + in.diffuse.b * level.b};
}

// The general model (toon_model.hpp); `lanes` are the lanes that are read (the ramp's gathers).
template <class F, class M>
CELRAY_SHADE Rgb<F> modelColor(const ToonModel& model, const ShadeInput<F, M>& in, const glm::vec3& light, M lanes) {
    const Rgb<F> black{splat(0.0f), splat(0.0f), splat(0.0f)};
    // Neither bands nor texels: a ramp whose file was never read (loadToonRamp); no band to index.
    Rgb<F> color;
    if (model.bands.empty() && model.ramp.empty()) {
        color = {in.ambient.r + in.diffuse.r, in.ambient.g + in.diffuse.g, in.ambient.b + in.diffuse.b};
        return selectRgb(in.silhouette, black, color);
    }
    if (!model.ramp.empty()) {
        // A ramp is one band: the shadow colour takes the shadowed and unlit points.
        const M lowest = in.shadowed | maskNot(in.intensity > 0.0f);
        const Rgb<F> ramp = rampColor(model, in, lanes);
        const Rgb<F> lit{ramp.r * light.r, ramp.g * light.g, ramp.b * light.b};
        color = model.shadowMode != ShadowColorMode::None ? selectRgb(lowest, lowestColor(model, in, black), lit)
                                                          : selectRgb(lowest, ramp, lit);
    } else {
        // A shadowed point is flat lowest band, whatever the softness at the first edge.
        color = selectRgb(in.shadowed, bandColor(model, in, light, 0), bandsColor(model, in, light));
    }
    const ToonHighlight& h = model.highlight;
    if (h.enabled) {
        const F s = edgeWeight(in.intensity, h.threshold, h.softness);
        Rgb<F> spot = h.hasColor ? rgbOf<F>(h.color) : Rgb<F>{color.r * h.multiplier, color.g * h.multiplier, color.b * h.multiplier};
        // glm::max(spot, color): spot < color ? color : spot.
        if (!h.allowDarker) spot = {select(spot.r < color.r, color.r, spot.r), select(spot.g < color.g, color.g, spot.g),
                                    select(spot.b < color.b, color.b, spot.b)};
        const Rgb<F> lit = selectRgb(s >= 1.0f, spot, blendRgb(color, spot, s));
        color = selectRgb((s > 0.0f) & maskNot(in.shadowed), lit, color);
    }
    const ToonRim& r = model.rim;
    if (r.enabled) {
        // The rim's weight rises as N.V falls below the threshold.
        F s = 1.0f - edgeWeight(in.facing, r.threshold, r.width);
        // The falloff's exponent; 1 skips it, so the linear rim stays bit for bit what it was.
        if (r.power != 1.0f) s = powLanes(s, r.power);
        const Rgb<F> rim = rgbOf<F>(r.color);
        const Rgb<F> rimmed = selectRgb(s >= 1.0f, rim, blendRgb(color, rim, s));
        M on = s > 0.0f;
        if (r.litSideOnly) on = on & (in.intensity > 0.0f);
        on = on & maskNot(in.spared);
        color = selectRgb(on, rimmed, color);
    }
    return selectRgb(in.silhouette, black, color);
}

// The colour of one point (or lanes): the general model when the preset has one, else the
// seed's bands. lightColor is read by the general model only.
template <class F, class M>
CELRAY_SHADE Rgb<F> shadePoint(const ToonPreset& preset, const glm::vec3& lightColor, const ShadeInput<F, M>& in, M lanes) {
    if (preset.model) return modelColor(*preset.model, in, lightColor, lanes);
    return seedColor(preset, in);
}

#include "toon/shading/shade_geometry.inc"
#include "toon/shading/shade_occlusion.inc"
