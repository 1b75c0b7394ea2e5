#include "toon/scene/principal_axes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "toon/scene/world_geometry.hpp"

namespace celray {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Sums relative to one vertex of the scene, not the origin: a model far from the origin would
// otherwise lose its covariance to cancellation in second/area - centroid * centroid.
glm::dvec3 firstPoint(const Scene& scene) {
    for (const SceneObject& object : scene.objects)
        if (object.mesh && object.mesh->vertexCount() > 0) return world::worldPoint(object, 0);
    return glm::dvec3(0.0);
}

struct Sums {
    double weight = 0.0;
    glm::dvec3 first{0.0};
    glm::dmat3 second{0.0};
};

void add(Sums& into, const Sums& part) {
    into.weight += part.weight;
    into.first += part.first;
    into.second += part.second;
}

SurfaceMoments fromSums(const Sums& sums, const glm::dvec3& origin) {
    SurfaceMoments moments;
    moments.area = sums.weight;
    const glm::dvec3 mean = sums.first / sums.weight;
    moments.centroid = origin + mean;
    moments.covariance = sums.second / sums.weight - glm::outerProduct(mean, mean);
    return moments;
}

}  // namespace

SurfaceMoments surfaceMoments(const Scene& scene) {
    const glm::dvec3 origin = firstPoint(scene);
    // A uniformly filled triangle abc has mean s/3 and second moment (aa' + bb' + cc' + ss') / 12,
    // s = a + b + c: exact, so no sampling of the surface is needed.
    const Sums surface = world::foldTriangles(
        scene, Sums{},
        [&](Sums& sums, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
            a -= origin, b -= origin, c -= origin;
            const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
            const glm::dvec3 s = a + b + c;
            sums.weight += area;
            sums.first += area / 3.0 * s;
            sums.second += area / 12.0 *
                           (glm::outerProduct(a, a) + glm::outerProduct(b, b) + glm::outerProduct(c, c) + glm::outerProduct(s, s));
        },
        add);
    if (surface.weight > 0.0 && std::isfinite(surface.weight)) return fromSums(surface, origin);
    const Sums vertices = world::foldVertices(
        scene, Sums{},
        [&](Sums& sums, glm::dvec3 p) {
            p -= origin;
            sums.weight += 1.0;
            sums.first += p;
            sums.second += glm::outerProduct(p, p);
        },
        add);
    SurfaceMoments moments = vertices.weight > 0.0 ? fromSums(vertices, origin) : SurfaceMoments{};
    moments.area = 0.0;
    return moments;
}

SymmetricEigen symmetricEigen(const glm::dmat3& m) {
    // glm has no eigen-solver. Cyclic Jacobi: each rotation zeroes one off-diagonal element. It is
    // stable for any symmetric matrix, returns orthonormal vectors even for repeated eigenvalues (a
    // sphere, a cube: exactly the identity for a diagonal matrix) and converges quadratically, in a
    // handful of sweeps for 3x3. glm is column-major: a[col][row].
    glm::dmat3 a = m, v(1.0);
    for (int sweep = 0; sweep < 32; ++sweep) {
        const double off = a[1][0] * a[1][0] + a[2][0] * a[2][0] + a[2][1] * a[2][1];
        const double diagonal = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (!(off > 1e-30 * diagonal)) break;  // converged (or NaN: stop, the caller checks)
        for (int p = 0; p < 2; ++p) {
            for (int q = p + 1; q < 3; ++q) {
                const double apq = a[q][p];
                if (apq == 0.0) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                glm::dmat3 j(1.0);
                j[p][p] = c, j[q][q] = c, j[q][p] = s, j[p][q] = -s;
                a = glm::transpose(j) * a * j;
                a[q][p] = a[p][q] = 0.0;
                v = v * j;
            }
        }
    }
    return SymmetricEigen{glm::dvec3(a[0][0], a[1][1], a[2][2]), v};
}

PrincipalFrame choosePrincipalFrame(const SymmetricEigen& eigen, const glm::dvec3& upReference) {
    PrincipalFrame frame;
    const glm::dvec3 up = glm::normalize(upReference);
    glm::dvec3 frontReference = glm::cross(glm::dvec3(1.0, 0.0, 0.0), up);  // +Z for +Y up, -Y for +Z up
    if (glm::length(frontReference) < 0.1) frontReference = glm::dvec3(0.0, 0.0, 1.0) - up.z * up;
    frontReference = glm::normalize(frontReference);

    // Eigenspaces: axes in order of variance, largest first; variances within 1 % of the largest
    // form one space, inside which the shape does not single out any direction.
    int order[3] = {0, 1, 2};
    std::stable_sort(order, order + 3, [&](int i, int j) { return eigen.values[i] > eigen.values[j]; });
    const double largest = std::max(eigen.values[order[0]], 0.0);
    std::vector<std::vector<glm::dvec3>> spaces;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 axis = eigen.vectors[order[k]];
        if (k > 0 && eigen.values[order[k - 1]] - eigen.values[order[k]] <= 0.01 * largest) spaces.back().push_back(axis);
        else spaces.push_back({axis});
    }
    auto project = [](const std::vector<glm::dvec3>& space, const glm::dvec3& v) {
        glm::dvec3 p(0.0);
        for (const glm::dvec3& axis : space) p += glm::dot(v, axis) * axis;
        return p;
    };
    // The longest projection of the reference is the principal direction closest to it, and it
    // agrees with its sign. Spaces come largest variance first, so a tie keeps the larger extent.
    std::size_t upSpace = 0;
    glm::dvec3 best(0.0);
    for (std::size_t i = 0; i < spaces.size(); ++i) {
        const glm::dvec3 p = project(spaces[i], up);
        if (glm::length(p) > glm::length(best) + 1e-9) best = p, upSpace = i;
    }
    frame.up = glm::normalize(best);
    best = glm::dvec3(0.0);
    for (std::size_t i = 0; i < spaces.size(); ++i) {
        glm::dvec3 p = project(spaces[i], frontReference);
        if (i == upSpace) p -= glm::dot(frontReference, frame.up) * frame.up;  // what is left of that space
        if (glm::length(p) > glm::length(best) + 1e-9) best = p;
    }
    const glm::dvec3 principalFront = glm::normalize(best - glm::dot(best, frame.up) * frame.up);
    // No roll: the picture's up is the reference up itself (the file's +Y, or --up), never a tilted
    // principal axis, so a model whose shape leans (the Stanford bunny's axes are ~44 degrees off its
    // file's Y) is not shown rolled. The principal axes choose which way is front: the principal front
    // turned level about that up. Where it stands nearly upright, the reference front is kept.
    frame.up = up;
    glm::dvec3 level = principalFront - glm::dot(principalFront, up) * up;
    if (!finite(level) || glm::length(level) < 0.2) level = frontReference;
    frame.front = glm::normalize(level);
    frame.right = glm::cross(frame.up, frame.front);
    return frame;
}

PrincipalFrame principalFrame(const Scene& scene, const glm::vec3& upReference) {
    const SurfaceMoments moments = surfaceMoments(scene);
    PrincipalFrame frame = choosePrincipalFrame(symmetricEigen(moments.covariance), glm::dvec3(upReference));
    frame.center = moments.centroid;
    return frame;
}

}  // namespace celray
