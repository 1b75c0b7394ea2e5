#pragma once
// The principal axes of a scene's surface and the rule that names them up, front and right: what
// the framing (framing.cpp) looks along. World space, in double throughout: a model far from the
// origin, or one spanning up to kMaxGeometryCoordinate, must still give finite axes.
#include <glm/glm.hpp>

#include <celray/scene.hpp>

namespace celray {

// Area-weighted moments of the surface (the exact second moments of uniformly filled triangles),
// so a finely and a coarsely tessellated part of one shape weigh the same. When the total area is
// zero or not finite, the vertices are weighted equally instead.
struct SurfaceMoments {
    glm::dvec3 centroid{0.0};
    glm::dmat3 covariance{0.0};
    double area = 0.0;
};
SurfaceMoments surfaceMoments(const Scene& scene);

struct SymmetricEigen {
    glm::dvec3 values{0.0};
    glm::dmat3 vectors{1.0};  // column i belongs to values[i]; orthonormal
};
// Eigenvalues and eigenvectors of a symmetric 3x3 matrix.
SymmetricEigen symmetricEigen(const glm::dmat3& m);

struct PrincipalFrame {
    glm::dvec3 center{0.0};  // the area-weighted centroid
    glm::dvec3 right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0}, front{0.0, 0.0, 1.0};  // orthonormal, right = cross(up, front)
};

// Names the eigenvectors up / front / right by the rule of <celray/framing.hpp>.
PrincipalFrame choosePrincipalFrame(const SymmetricEigen& eigen, const glm::dvec3& upReference);

PrincipalFrame principalFrame(const Scene& scene, const glm::vec3& upReference);

}  // namespace celray
