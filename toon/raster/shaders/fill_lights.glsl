// Shared by the fragment shaders that add the fill lights (toon.frag, and a user's
// --raster-shaders phong.frag): each says #include "fill_lights.glsl" after declaring fragPosition and
// bandThreshold, and toon/raster/shader_sources.cpp puts this text there.
// The lights beyond the key (toon/shading/fill_light.hpp has the rule this mirrors), view space.
const int kMaxFillLights = 7;
uniform int fillLightCount;
uniform int fillLightType[kMaxFillLights];  // 0 point, 1 directional, 2 spot
uniform vec3 fillLightPosition[kMaxFillLights];
uniform vec3 fillLightDirection[kMaxFillLights];  // unit, the way the light travels
uniform vec3 fillLightRadiance[kMaxFillLights];   // color * intensity
uniform float fillLightCosInner[kMaxFillLights];
uniform float fillLightCosOuter[kMaxFillLights];
const float kFillStepWidth = 0.05;

float fillLightWeight(int i, vec3 normal) {
    vec3 towards = -fillLightDirection[i];
    if (fillLightType[i] != 1) {
        vec3 d = fillLightPosition[i] - fragPosition;
        float len2 = dot(d, d);
        if (!(len2 > 0.0)) return 0.0;
        towards = d / sqrt(len2);
    }
    float weight = smoothstep(bandThreshold, bandThreshold + kFillStepWidth, dot(normal, towards));
    if (fillLightType[i] == 2) weight *= smoothstep(fillLightCosOuter[i], fillLightCosInner[i], -dot(towards, fillLightDirection[i]));
    return weight;
}
