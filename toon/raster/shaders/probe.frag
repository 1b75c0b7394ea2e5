#version 330 core
// The comparison's auxiliary pass: linked with the same vertex shader as the colour pass, it writes
// what the seed's fragment shader decides on (the intensity and N.V before any threshold) and which
// object and triangle the fragment belongs to, so the band and the coverage of each raster pixel are
// known exactly instead of being guessed from its colour. It also writes gl_FragCoord.z, the depth
// the depth test compares before the 24-bit buffer rounds it, so z-fighting can be recognised.

in vec3 fragNormal;
in vec3 fragPosition;
in vec4 lightVSPosition;

uniform int pointLighting;
uniform uint objectIndex;
uniform uint primitiveBase;  // the first triangle of this draw in the object's index buffer

#include "key_light.glsl"

layout(location = 0) out vec4 probeValues;  // intensity, facing, window-space depth, unused
layout(location = 1) out uvec2 probeIds;    // object + 1, triangle + 1 (0 is "no surface")

void main() {
    vec3 lightDir = normalize(vec3(lightVSPosition));
    if (pointLighting != 0 && lightVSPosition.w != 0.0) {lightDir = normalize(vec3(lightVSPosition) - fragPosition);}
    float intensidad = max(0.0, dot(normalize(fragNormal), lightDir));
    if (keyScales != 0) {intensidad = keyLightIntensity(intensidad);}
    vec3 viewDir = normalize(-fragPosition);
    float silueta = max(0.0,dot(normalize(fragNormal),viewDir));
    probeValues = vec4(intensidad, silueta, gl_FragCoord.z, 0.0);
    probeIds = uvec2(objectIndex + 1u, primitiveBase + uint(gl_PrimitiveID) + 1u);
}
