#pragma once
// How a bare mesh file becomes a scene: the camera frames the mesh's bounding sphere.
//
// Rule: the sphere's centre is the centre of the mesh's bounding box and its radius the largest
// distance from there to a vertex. The camera looks at the centre from the direction (0.35, 0.45, 1)
// (front, a little above and to the right), fovy 45 degrees, at the distance where the sphere fills
// 90 % of the narrower field of view; near and far enclose the sphere with a margin. The light sits
// behind the eye, above and to the right, at the viewing distance, so the seed's lighting shows all
// three bands.
#include <celray/scene.hpp>

namespace celray {

struct BoundingSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};

BoundingSphere boundingSphere(const TriangleMesh& mesh);

// Fills camera and light of the scene for the sphere; image settings must already be set.
void frameSphere(Scene& scene, const BoundingSphere& sphere);

}  // namespace celray
