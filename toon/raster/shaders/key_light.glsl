// Shared by the fragment shaders that scale the band intensity (toon.frag, and a user's
// --raster-shaders phong.frag): each says #include "key_light.glsl" after declaring fragPosition,
// and toon/raster/shader_sources.cpp puts this text there (GLSL 3.30 has no #include of its own).
// The key light's intensity and cone (toon/shading/key_light.hpp has the rule this mirrors), view
// space; keyScales 0 (the seed's light, and GL's default) leaves the intensity as it is.
uniform int keyScales;
uniform float keyIntensity;
uniform int keyIsSpot;
uniform vec3 keySpotPosition;
uniform vec3 keySpotDirection;  // unit, the way the light travels
uniform float keyCosInner;
uniform float keyCosOuter;

float keyLightIntensity(float intensity) {
    float scaled = intensity * keyIntensity;
    if (keyIsSpot != 0) {
        vec3 d = keySpotPosition - fragPosition;
        float len2 = dot(d, d);
        if (!(len2 > 0.0)) return 0.0;
        scaled *= smoothstep(keyCosOuter, keyCosInner, -dot(d / sqrt(len2), keySpotDirection));
    }
    return scaled;
}
