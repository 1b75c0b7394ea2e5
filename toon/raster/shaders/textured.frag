#version 330 core
// toon_preset.frag with the diffuse colour multiplied by the material's texture (trilinear, from
// the mipmapped image toon/image reads): the fragment shader of textured objects only, so an
// untextured object is drawn by the seed's program exactly as before.

in vec3 fragNormal;
in vec3 fragPosition;
in vec4 lightVSPosition;
in vec2 fragTexcoord;

uniform sampler2D diffuseTexture;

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
    vec3 diffuse = diffuseColor * texture(diffuseTexture, fragTexcoord).rgb;
    color+= diffuse * intensidad;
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
        for (int i = 0; i < fillLightCount; ++i) color += (diffuseColor * texture(diffuseTexture, fragTexcoord).rgb) * fillLightRadiance[i] * fillLightWeight(i, normalize(fragNormal));
    }
    fragColor=vec4(color,1.f);
}
