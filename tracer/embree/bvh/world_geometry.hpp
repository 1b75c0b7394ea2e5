#pragma once
// Private to tracer/embree/bvh: what a build and an update (TraceScene::update) compute alike from
// an object's mesh and model, so that an updated TraceScene holds the very numbers a fresh one would.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh.hpp>

namespace celray {

// Writes mesh.positions through `model` into `vertices` (Embree's buffer) and returns the largest
// absolute coordinate written (a maximum: exact in any order, so for any thread count).
float copyWorldVertices(const TriangleMesh& mesh, const glm::mat4& model, glm::vec3* vertices);

// The largest absolute world coordinate of an instanced object: its mesh's bounding box corners
// under its model. For a model without rotation that is exactly what baking gives (each world
// coordinate then follows one mesh coordinate, monotonically); with rotation it is an upper bound.
float instanceScale(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& model);

// The cofactor matrix of m: cof(m) * cross(a, b) = cross(m * a, m * b).
glm::mat3 cofactor(const glm::mat3& m);

// What Embree was given of a mesh: its vertex and triangle counts, where its triangle array is
// (Embree reads it in place) and a hash of its positions and triangles. A mesh edited after the
// build (the same object, other numbers) no longer matches, and TraceScene::update rebuilds.
struct MeshFingerprint {
    std::size_t vertices = 0, triangles = 0;
    const void* triangleData = nullptr;
    std::uint64_t hash = 0;
    bool operator==(const MeshFingerprint& o) const {
        return vertices == o.vertices && triangles == o.triangles && triangleData == o.triangleData && hash == o.hash;
    }
    bool operator!=(const MeshFingerprint& o) const { return !(*this == o); }
};

// Deterministic for any thread count (fixed chunks, folded in order); ~5 ms for a 1M-triangle mesh.
MeshFingerprint meshFingerprint(const TriangleMesh& mesh);

// Each distinct mesh of `meshes` once, in the order of first use, with its fingerprint.
std::vector<std::pair<const TriangleMesh*, MeshFingerprint>> fingerprintMeshes(const std::vector<const TriangleMesh*>& meshes);

}  // namespace celray
