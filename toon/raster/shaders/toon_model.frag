#version 330 core
// The general toon model (toon/shading/toon_model.cpp) statement for statement: flat bands or a
// ramp, band softness, the shadow colour on the lowest band, the highlight and the rim, the light's
// colour on the lit bands. The raster version casts no shadows, so no point is shadowed here.
// Textured draws compile it with TEXTURED defined (shader_sources.cpp): diffuse * texture, as
// textured.frag does for the seed's shading.

in vec3 fragNormal;
in vec3 fragPosition;
in vec4 lightVSPosition;
#ifdef TEXTURED
in vec2 fragTexcoord;
uniform sampler2D diffuseTexture;
#endif

uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 lightColor;
uniform float silhouetteThreshold;  // the N.V line's cutoff, -1 when it is off
uniform int pointLighting;

// The ToonModel (toon_model_uniforms.cpp sets them; the sizes are kMaxToonBands, kMaxRampTexels).
uniform int bandCount;
uniform float bandAbove[16];
uniform int bandHasColor[16];
uniform vec3 bandColors[16];
uniform float bandLevel[16];
uniform int rampSize;  // 0: bands
uniform vec3 rampTexels[256];
uniform float bandSoftness;
uniform int shadowMode;  // 0 none, 1 colour, 2 tint of the diffuse colour
uniform vec3 shadowColor;
uniform int highlightOn;
uniform float highlightAt;
uniform float highlightSoftness;
uniform int highlightHasColor;
uniform vec3 highlightColor;
uniform float highlightMultiplier;
uniform int highlightAllowDarker;
uniform int rimOn;
uniform float rimThreshold;
uniform float rimWidth;
uniform vec3 rimColor;
uniform int rimLitSideOnly;

#include "key_light.glsl"

// The lights beyond the key, added after the model's colour as toon_preset.frag adds them
// (toon/shading/fill_light.hpp has the rule); their step sits at the preset's bandThreshold.
uniform float bandThreshold;
#include "fill_lights.glsl"

out vec4 fragColor;
vec3 diffuse;

vec3 blend(vec3 a, vec3 b, float t) { return a * (1.0 - t) + b * t; }

float edgeWeight(float value, float edge, float width) {
    if (!(width > 0.0)) return value > edge ? 1.0 : 0.0;
    float t = (value - (edge - width * 0.5)) / width;
    return min(max(t, 0.0), 1.0);
}

vec3 lowestColor(vec3 own) {
    if (shadowMode == 1) return shadowColor;
    if (shadowMode == 2) return diffuse * shadowColor;
    return own;
}

vec3 bandColor(int k) {
    vec3 own = bandHasColor[k] != 0 ? bandColors[k] : ambientColor + diffuse * bandLevel[k];
    if (k == 0) return lowestColor(own);
    return own * lightColor;
}

vec3 rampColor(float intensity) {
    if (rampSize == 1) return ambientColor + diffuse * rampTexels[0];
    float x = min(max(intensity, 0.0), 1.0) * float(rampSize - 1);
    int i = min(int(floor(x)), rampSize - 2);
    float t = x - float(i);
    return ambientColor + diffuse * blend(rampTexels[i], rampTexels[i + 1], t);
}

int bandOf(float intensity) {
    int b = 0;
    for (int i = 1; i < bandCount; ++i)
        if (intensity > bandAbove[i]) b = i;
    return b;
}

vec3 bandsColor(float intensity) {
    int b = bandOf(intensity);
    float w = bandSoftness;
    if (w > 0.0) {
        float halfWidth = w * 0.5;
        if (b >= 1 && intensity < bandAbove[b] + halfWidth)
            return blend(bandColor(b - 1), bandColor(b), edgeWeight(intensity, bandAbove[b], w));
        if (b + 1 < bandCount && intensity > bandAbove[b + 1] - halfWidth)
            return blend(bandColor(b), bandColor(b + 1), edgeWeight(intensity, bandAbove[b + 1], w));
    }
    return bandColor(b);
}

void main() {
    diffuse = diffuseColor;
#ifdef TEXTURED
    diffuse = diffuseColor * texture(diffuseTexture, fragTexcoord).rgb;
#endif
    vec3 lightDir = normalize(vec3(lightVSPosition));
    if (pointLighting != 0 && lightVSPosition.w != 0.0) {lightDir = normalize(vec3(lightVSPosition) - fragPosition);}
    float intensity = max(0.0, dot(normalize(fragNormal), lightDir));
    if (keyScales != 0) {intensity = keyLightIntensity(intensity);}
    vec3 viewDir = normalize(-fragPosition);
    float facing = max(0.0, dot(normalize(fragNormal), viewDir));
    if (facing <= silhouetteThreshold) {fragColor = vec4(0.0, 0.0, 0.0, 1.0); return;}
    vec3 color;
    if (rampSize > 0) {
        bool lowest = !(intensity > 0.0);
        color = lowest && shadowMode != 0 ? lowestColor(vec3(0.0)) : rampColor(intensity);
        if (!lowest) color = color * lightColor;
    } else {
        color = bandsColor(intensity);
    }
    if (highlightOn != 0) {
        float s = edgeWeight(intensity, highlightAt, highlightSoftness);
        if (s > 0.0) {
            vec3 spot = highlightHasColor != 0 ? highlightColor : color * highlightMultiplier;
            if (highlightAllowDarker == 0) spot = max(spot, color);
            color = s >= 1.0 ? spot : blend(color, spot, s);
        }
    }
    if (rimOn != 0 && (rimLitSideOnly == 0 || intensity > 0.0)) {
        float s = 1.0 - edgeWeight(facing, rimThreshold, rimWidth);
        if (s > 0.0) color = s >= 1.0 ? rimColor : blend(color, rimColor, s);
    }
    for (int i = 0; i < fillLightCount; ++i) color += diffuse * fillLightRadiance[i] * fillLightWeight(i, normalize(fragNormal));
    fragColor = vec4(color, 1.0);
}
