#version 330 core
// The seed's phong.frag with its numbers turned into uniforms (set from the scene's ToonPreset) and
// the "point" lighting mode added. Statement for statement the seed's computation, so with the seed
// preset's numbers it writes the same pixels as phong.frag; celray uses phong.frag itself then.

in vec3 fragNormal;
in vec3 fragPosition;
in vec4 lightVSPosition;

uniform vec3 ambientColor;
uniform vec3 specularColor;
uniform vec3 diffuseColor;
uniform vec3 emissionColor;
uniform float opacity;
uniform float shininess;

uniform float ambientStrength;
uniform vec3 lightColor;

// The ToonPreset.
uniform float silhouetteThreshold;
uniform float bandThreshold;
uniform float highlightThreshold;
uniform float midScale;
uniform float lowScale;
uniform int pointLighting;  // 1: L = normalize(light - P) for a point light (w = 1)

#include "key_light.glsl"

#include "fill_lights.glsl"

out vec4 fragColor;
vec3 color;

void calcularColor( float intensidad){
    color=ambientColor;
    color+= diffuseColor * intensidad;
}
void main() {
    vec3 lightDir = normalize(vec3(lightVSPosition));
    if (pointLighting != 0 && lightVSPosition.w != 0.0) {lightDir = normalize(vec3(lightVSPosition) - fragPosition);}
    float intensidad = max(0.0, dot(normalize(fragNormal), lightDir));
    if (keyScales != 0) {intensidad = keyLightIntensity(intensidad);}
    calcularColor(intensidad);
    vec3 aux=vec3(color);
    vec3 viewDir = normalize(-fragPosition);
    float silueta = max(0.0,dot(normalize(fragNormal),viewDir));
    if (silueta <= silhouetteThreshold) {aux = vec3(0,0,0);}
    if (intensidad>highlightThreshold ){aux*=shininess;}
    if (intensidad>bandThreshold && intensidad<highlightThreshold){color =aux*midScale;}
    else {color=aux *lowScale;}
    if (silueta > silhouetteThreshold) {
        for (int i = 0; i < fillLightCount; ++i) color += diffuseColor * fillLightRadiance[i] * fillLightWeight(i, normalize(fragNormal));
    }
    fragColor=vec4(color,1.f);
}
