#pragma once
// Scenes in code for the feature-line tests, with the camera maths to know where a line must be.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene.hpp>
#include "tracer/embree/renderer.hpp"

namespace celray::testing {

// A cube of the given half size around the origin, 8 shared corners, 12 triangles wound outward.
inline TriangleMesh makeCube(float half) {
    MeshArrays arrays;
    for (int k = 0; k < 8; ++k)
        arrays.positions.push_back(glm::vec3((k & 1) ? half : -half, (k & 2) ? half : -half, (k & 4) ? half : -half));
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        arrays.triangles.push_back(glm::uvec3(f[0], f[1], f[2]));
        arrays.triangles.push_back(glm::uvec3(f[0], f[2], f[3]));
    }
    return *meshFromArrays(arrays, "cube").mesh;
}

// Two meshes as one (one object, so their boundary is a depth line, not an outline).
inline TriangleMesh mergeMeshes(const TriangleMesh& a, const TriangleMesh& b) {
    TriangleMesh out = a;
    const auto offset = std::uint32_t(a.positions.size());
    out.positions.insert(out.positions.end(), b.positions.begin(), b.positions.end());
    out.normals.insert(out.normals.end(), b.normals.begin(), b.normals.end());
    for (const glm::uvec3& t : b.triangles) out.triangles.push_back(t + glm::uvec3(offset));
    return out;
}

inline Scene lineScene(const std::vector<TriangleMesh>& meshes, int width, int height, glm::vec3 eye, float lineWidth) {
    Scene scene;
    scene.source = "line test";
    scene.image.width = width;
    scene.image.height = height;
    scene.camera.eye = eye;
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.fovy = 40.0f;
    scene.camera.near = 0.05f;
    scene.camera.far = 200.0f;
    scene.keyLight().setSeedPosition(glm::vec4(eye + glm::vec3(2.0f, 3.0f, 1.0f), 1.0f));  // off the eye: the seed lighting needs a direction
    scene.toon.silhouetteLine = false;
    scene.lines.enabled = true;
    scene.lines.width = lineWidth;
    // The cube's 8 corners are shared (smooth-shaded): the tests of where a crease lies draw them by
    // face angle alone; line_cleanup_test.cpp tests the default, creases where the shading breaks.
    scene.lines.creaseOnSmooth = true;
    for (const TriangleMesh& mesh : meshes) {
        SceneObject object;
        object.mesh = std::make_shared<TriangleMesh>(mesh);
        scene.objects.push_back(object);
    }
    return scene;
}

// Where a world point lands in the image, in pixel units (origin top-left, centres at +0.5).
inline glm::dvec2 toPixel(const Scene& scene, glm::vec3 p) {
    const glm::dvec4 clip = glm::dmat4(scene.camera.projection(scene.image.width, scene.image.height)) *
                            glm::dmat4(scene.camera.view()) * glm::dvec4(glm::dvec3(p), 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * scene.image.width, (1.0 - ndc.y) * 0.5 * scene.image.height};
}

inline double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + ab * t));
}

inline Framebuffer renderLines(const Scene& scene, int threads = 0, TileOrder order = TileOrder::Rows) {
    const TraceScene traced(scene);
    RenderOptions options;
    options.threads = threads;
    FramebufferOptions framebuffer;
    framebuffer.keepRecords = true;
    framebuffer.order = order;
    return renderFramebuffer(scene, traced, options, framebuffer);
}

inline int countKind(const Framebuffer& fb, LineKind kind) {
    int n = 0;
    for (std::size_t k = 0; k < fb.lineKind.size(); ++k) n += fb.lineKind[k] == kind && fb.lineStrength[k] > 0.0f;
    return n;
}

}  // namespace celray::testing
