#version 330 core
// celray's toon fragment shader: every built-in program but the seed's own phong.frag, which stays
// verbatim as the report's fixture (the seed preset's bit parity with it is the contract). One
// source, so a change to the look is made once; shader_sources.cpp picks the variant with a
// #define after #version (and a #line, so messages keep this file's line numbers):
//   (none)         the seed's computation with its numbers as uniforms (the ToonPreset), the
//                  "point" lighting mode, the key light's intensity and cone, the fill lights; with
//                  the seed's numbers it writes phong.frag's pixels, statement for statement
//   TEXTURED       the diffuse colour times the material's texture (trilinear, from the mipmapped
//                  image toon/image reads); combines with GENERAL_MODEL
//   GENERAL_MODEL  the general toon model (toon/shading/toon_model.cpp) in place of the seed's bands
//   PROBE          the comparison's auxiliary pass: what the shading decides on (the intensity and
//                  N.V before any threshold), the window-space depth before the 24-bit buffer rounds
//                  it (so z-fighting can be recognised) and the object and triangle, instead of a colour
// A --raster-shaders phong.frag may start as a copy of this file (it then runs the first variant).

// ---- The prologue every variant shares: the surface, the key light, the facing -------------------
in vec3 fragNormal;
in vec3 fragPosition;
in vec4 lightVSPosition;
#ifdef TEXTURED
in vec2 fragTexcoord;
uniform sampler2D diffuseTexture;
#endif

uniform int pointLighting;  // 1: L = normalize(light - P) for a point light (w = 1)

#include "key_light.glsl"

// The band intensity I = max(0, N.L), scaled by the key light's intensity and cone.
float bandIntensity() {
    vec3 lightDir = normalize(vec3(lightVSPosition));
    if (pointLighting != 0 && lightVSPosition.w != 0.0) {lightDir = normalize(vec3(lightVSPosition) - fragPosition);}
    float intensidad = max(0.0, dot(normalize(fragNormal), lightDir));
    if (keyScales != 0) {intensidad = keyLightIntensity(intensidad);}
    return intensidad;
}

// N.V clamped at 0: the seed's "silueta", which the silhouette threshold cuts. Towards the eye is
// -fragPosition under a perspective camera (the seed's formula), view space's +z under a parallel one.
uniform int parallelView;

float viewFacing() {
    vec3 viewDir = parallelView != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-fragPosition);
    return max(0.0, dot(normalize(fragNormal), viewDir));
}

// The flat-triangle bound of the N.V line and the rim (toon/shading/shade_geometry.inc's
// flatTriangle): 0 under the presets that have it. The tracer tests the triangle's three vertex
// normals for parallel; a fragment sees only the interpolated one, whose screen-space change is
// zero up to rounding (about 1e-7 a pixel) on such a triangle and at least about 1 / (the
// surface's radius of curvature in pixels) on a curved one: 1e-5 a pixel stands between the two.
uniform int grazingFlat;

bool sparedFlat() {
    vec3 n = normalize(fragNormal);
    return grazingFlat == 0 && length(dFdx(n)) + length(dFdy(n)) < 1e-5;
}

#ifdef PROBE
uniform uint objectIndex;
uniform uint primitiveBase;  // the first triangle of this draw in the object's index buffer

layout(location = 0) out vec4 probeValues;  // intensity, facing, window-space depth, unused
layout(location = 1) out uvec2 probeIds;    // object + 1, triangle + 1 (0 is "no surface")

void main() {
    probeValues = vec4(bandIntensity(), viewFacing(), gl_FragCoord.z, 0.0);
    probeIds = uvec2(objectIndex + 1u, primitiveBase + uint(gl_PrimitiveID) + 1u);
}
#else
// ---- The colour variants: the material, the lights beyond the key --------------------------------
uniform vec3 ambientColor;
uniform vec3 specularColor;
uniform vec3 diffuseColor;
uniform vec3 emissionColor;
uniform float opacity;
uniform float shininess;

uniform float ambientStrength;
uniform vec3 lightColor;

uniform float silhouetteThreshold;  // the N.V line's cutoff, -1 when it is off
uniform float bandThreshold;        // the seed's band step; the fill lights' step sits there too

#include "fill_lights.glsl"

out vec4 fragColor;

// The material's diffuse colour, times its texture on textured draws.
vec3 surfaceDiffuse() {
#ifdef TEXTURED
    return diffuseColor * texture(diffuseTexture, fragTexcoord).rgb;
#else
    return diffuseColor;
#endif
}

// The fill lights, added after the toon colour (toon/shading/fill_light.hpp has the rule).
vec3 withFillLights(vec3 color, vec3 diffuse) {
    for (int i = 0; i < fillLightCount; ++i) color += diffuse * fillLightRadiance[i] * fillLightWeight(i, normalize(fragNormal));
    return color;
}

#ifndef GENERAL_MODEL
// ---- The seed preset's bands: phong.frag with its numbers as uniforms ----------------------------
uniform float highlightThreshold;
uniform float midScale;
uniform float lowScale;

vec3 color;

void calcularColor( float intensidad){
    color=ambientColor;
    color+= surfaceDiffuse() * intensidad;
}
void main() {
    bool spared = sparedFlat();
    float intensidad = bandIntensity();
    calcularColor(intensidad);
    vec3 aux=vec3(color);
    float silueta = viewFacing();
    if (silueta <= silhouetteThreshold && !spared) {aux = vec3(0,0,0);}
    if (intensidad>highlightThreshold ){aux*=shininess;}
    if (intensidad>bandThreshold && intensidad<highlightThreshold){color =aux*midScale;}
    else {color=aux *lowScale;}
    if (silueta > silhouetteThreshold || spared) {color = withFillLights(color, surfaceDiffuse());}
    fragColor=vec4(color,1.f);
}
#else
// ---- The general toon model (toon/shading/toon_model.cpp) statement for statement: flat bands or
// a ramp, band softness, the shadow colour on the lowest band, the highlight and the rim, the
// light's colour on the lit bands. The raster version casts no shadows: no point is shadowed here.
// The ToonModel is one uniform struct, `model`, declared in this file's prologue from the C++
// field tables (toon_model_uniforms.cpp generates and fills it): model.softness, model.rim.power.
// The array sizes are the C++ limits kMaxToonBands and kMaxRampTexels, which shader_sources.cpp
// defines; the counts are clamped to them, so a host that sets more never reads past an array.

vec3 diffuse;

vec3 blend(vec3 a, vec3 b, float t) { return a * (1.0 - t) + b * t; }

float edgeWeight(float value, float edge, float width) {
    if (!(width > 0.0)) return value > edge ? 1.0 : 0.0;
    float t = (value - (edge - width * 0.5)) / width;
    return min(max(t, 0.0), 1.0);
}

vec3 lowestColor(vec3 own) {
    if (model.shadowMode == 1) return model.shadowColor;
    if (model.shadowMode == 2) return diffuse * model.shadowColor;
    return own;
}

vec3 bandColor(int k) {
    vec3 own = model.bandHasColor[k] ? model.bandColors[k] : ambientColor + diffuse * model.bandLevel[k];
    if (k == 0) return lowestColor(own);
    return own * lightColor;
}

vec3 rampColor(float intensity) {
    if (model.rampSize == 1) return ambientColor + diffuse * model.rampTexels[0];
    int size = min(model.rampSize, CELRAY_MAX_RAMP_TEXELS);
    float x = min(max(intensity, 0.0), 1.0) * float(size - 1);
    int i = min(int(floor(x)), size - 2);
    float t = x - float(i);
    return ambientColor + diffuse * blend(model.rampTexels[i], model.rampTexels[i + 1], t);
}

int bandOf(float intensity) {
    int b = 0;
    for (int i = 1; i < min(model.bandCount, CELRAY_MAX_TOON_BANDS); ++i)
        if (intensity > model.bandAbove[i]) b = i;
    return b;
}

vec3 bandsColor(float intensity) {
    int b = bandOf(intensity);
    float w = model.softness;
    if (w > 0.0) {
        float halfWidth = w * 0.5;
        if (b >= 1 && intensity < model.bandAbove[b] + halfWidth)
            return blend(bandColor(b - 1), bandColor(b), edgeWeight(intensity, model.bandAbove[b], w));
        if (b + 1 < min(model.bandCount, CELRAY_MAX_TOON_BANDS) && intensity > model.bandAbove[b + 1] - halfWidth)
            return blend(bandColor(b), bandColor(b + 1), edgeWeight(intensity, model.bandAbove[b + 1], w));
    }
    return bandColor(b);
}

void main() {
    bool spared = sparedFlat();
    diffuse = surfaceDiffuse();
    float intensity = bandIntensity();
    float facing = viewFacing();
    if (facing <= silhouetteThreshold && !spared) {fragColor = vec4(0.0, 0.0, 0.0, 1.0); return;}
    vec3 color;
    if (model.rampSize > 0) {
        bool lowest = !(intensity > 0.0);
        color = lowest && model.shadowMode != 0 ? lowestColor(vec3(0.0)) : rampColor(intensity);
        if (!lowest) color = color * lightColor;
    } else {
        color = bandsColor(intensity);
    }
    if (model.highlight.enabled) {
        float s = edgeWeight(intensity, model.highlight.threshold, model.highlight.softness);
        if (s > 0.0) {
            vec3 spot = model.highlight.hasColor ? model.highlight.color : color * model.highlight.multiplier;
            if (!model.highlight.allowDarker) spot = max(spot, color);
            color = s >= 1.0 ? spot : blend(color, spot, s);
        }
    }
    if (model.rim.enabled && (!model.rim.litSideOnly || intensity > 0.0) && !spared) {
        float s = 1.0 - edgeWeight(facing, model.rim.threshold, model.rim.width);
        if (model.rim.power != 1.0) s = pow(s, model.rim.power);
        if (s > 0.0) color = s >= 1.0 ? model.rim.color : blend(color, model.rim.color, s);
    }
    fragColor = vec4(withFillLights(color, diffuse), 1.0);
}
#endif
#endif
