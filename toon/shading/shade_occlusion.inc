// Stepped ambient occlusion's darkening (toon_ao.hpp), part of the one shading source: included by
// shade_point.inc for each F. `blocked` is the share of a point's occlusion rays that were
// blocked (each ray already 0 or 1); it is cut into flat steps `threshold` apart, at most
// `steps`, and the colour is scaled by that step's keep factor. A point none of whose rays were
// blocked keeps its colour exactly: the select returns it untouched.
template <class F>
CELRAY_SHADE F occlusionStep(const ToonAmbientOcclusion& ao, F blocked) {
    const F k = floorLanes(blocked / ao.threshold);
    return select(k < float(ao.steps), k, splat(float(ao.steps)));
}

template <class F>
CELRAY_SHADE F occlusionKeepOf(const ToonAmbientOcclusion& ao, F step) {
    return 1.0f - ao.strength * (step / float(ao.steps));
}

template <class F>
CELRAY_SHADE Rgb<F> occludedColor(const ToonAmbientOcclusion& ao, const Rgb<F>& color, F blocked) {
    const F step = occlusionStep(ao, blocked);
    const F keep = occlusionKeepOf(ao, step);
    const Rgb<F> dark{color.r * keep, color.g * keep, color.b * keep};
    return selectRgb(step > 0.0f, dark, color);
}
