#version 330 core
// phong.vert with the mesh's texture coordinates passed on: the vertex shader of objects whose
// material has a texture. Untextured objects keep phong.vert itself.

in vec3 vertexPosition;
in vec3 vertexNormal;
in vec2 vertexTexcoord;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform vec4 lightPosition;

out vec3 fragPosition;
out vec3 fragNormal;
out vec4 lightVSPosition;
out vec2 fragTexcoord;

void main() {
    mat4 vm = viewMatrix * modelMatrix;
    vec4 vmp = vm * vec4(vertexPosition,1.f);
    fragPosition = vec3(vmp);
    gl_Position = projectionMatrix * vmp;
    fragNormal = mat3(transpose(inverse(vm))) * vertexNormal;
    lightVSPosition = viewMatrix * lightPosition;
    fragTexcoord = vertexTexcoord;
}
