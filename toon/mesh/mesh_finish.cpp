#include "toon/mesh/mesh_finish.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <celray/error.hpp>
#include "toon/base/timing.hpp"
#include "toon/mesh/mesh_topology.hpp"
#include "toon/mesh/mesh_weld.hpp"
#include "toon/mesh/smooth_normals.hpp"
#include "toon/mesh/vertex_normals.hpp"

namespace celray {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

bool isZeroArea(const std::vector<glm::vec3>& positions, const glm::uvec3& t) {
    return faceNormal(positions[t.x], positions[t.y], positions[t.z]) == glm::vec3(0.0f);
}

// Whether the file's normals are kept: bit for bit where they are unit length, renormalised where
// scaled. False (and arrays.normals cleared) when there are none, when they are to be recomputed or
// auto-smoothed, or when one is broken (then all are recomputed from the faces).
bool keepFileNormals(MeshArrays& arrays, const std::string& name, const MeshLoadOptions& options, TriangleMesh& mesh,
                     LoadedMesh& result) {
    if (arrays.normals.empty() || options.recomputeNormals || options.smoothAngle) {
        arrays.normals.clear();
        return false;
    }
    std::size_t broken = 0, rescaled = 0;
    for (glm::vec3& n : arrays.normals) {
        const float len = finite(n) ? std::sqrt(glm::dot(n, n)) : 0.0f;
        if (!(len > 0.0f) || !std::isfinite(len)) {
            ++broken;
            continue;
        }
        if (std::fabs(len - 1.0f) > 1e-3f) {
            ++rescaled;
            n /= len;
        }
    }
    if (broken > 0) {
        result.warnings.push_back(name + ": " + count(broken, "vertex normals") +
                                  " in the file are zero or non-finite; all normals recomputed from the faces");
        mesh.stats.repairedNormals = broken;
        arrays.normals.clear();
        return false;
    }
    if (rescaled > 0)
        result.warnings.push_back(name + ": " + count(rescaled, "vertex normals") + " in the file were not unit length; renormalised");
    mesh.stats.repairedNormals = rescaled;
    mesh.stats.normalsFromFile = true;
    return true;
}

// The weld and the normals, in that order: a weld changes which faces share a vertex, so normals
// computed or smoothed afterwards see the welded surface.
void takeNormals(MeshArrays& arrays, const std::string& name, const MeshLoadOptions& options, const MeshInput& input,
                 TriangleMesh& mesh, LoadedMesh& result) {
    // Normals the reader computed itself (an OBJ's faces without "vn", split at its corners) are
    // not the file's: kept as they are unless the mesh is to be welded, smoothed or recomputed.
    if (input.normalsComputed && !arrays.normals.empty()) {
        if (!options.weld && !options.smoothAngle && !options.recomputeNormals) {
            mesh.normals = std::move(arrays.normals);
            return;
        }
        arrays.normals.clear();
    }
    const bool fileNormals = keepFileNormals(arrays, name, options, mesh, result);
    if (options.weld) weldMeshVertices(arrays, fileNormals);
    if (options.smoothAngle)
        autoSmoothNormals(arrays, *options.smoothAngle);
    else if (!fileNormals && options.weld && !arrays.texcoords.empty())
        arrays.normals = normalsAcrossSeams(arrays.positions, arrays.triangles);
    else if (!fileNormals)
        arrays.normals = computeVertexNormals(arrays.positions, arrays.triangles);
    mesh.normals = std::move(arrays.normals);
}

}  // namespace

LoadedMesh finishMesh(MeshArrays arrays, const std::string& name, const MeshLoadOptions& options, const MeshInput& input) {
    LoadedMesh result;
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->source = name;
    mesh->stats.inputVertices = arrays.positions.size();
    mesh->stats.inputFaces = input.faces ? input.faces : arrays.triangles.size() + input.repeatedIndexTriangles;
    if (options.smoothAngle && !(*options.smoothAngle >= 0.0f && *options.smoothAngle <= 180.0f))  // NaN fails too
        throw fileError(name, "smooth angle " + (std::ostringstream() << *options.smoothAngle).str() + ": expected degrees from 0 to 180");
    if (arrays.positions.empty()) throw fileError(name, "the mesh is empty (no vertices)");
    if (arrays.triangles.empty() && input.repeatedIndexTriangles == 0)
        throw fileError(name, "has " + count(arrays.positions.size(), "vertices") + " but no triangles");
    if (!arrays.normals.empty() && arrays.normals.size() != arrays.positions.size())
        throw fileError(name, "has " + count(arrays.normals.size(), "normals") + " for " + count(arrays.positions.size(), "vertices") +
                                  " (give one per vertex, or none)");
    if (!arrays.texcoords.empty() && arrays.texcoords.size() != arrays.positions.size())
        throw fileError(name, "has " + count(arrays.texcoords.size(), "texture coordinates") + " for " + count(arrays.positions.size(), "vertices") +
                                  " (give one per vertex, or none)");
    for (std::size_t i = 0; i < arrays.texcoords.size(); ++i)
        if (!std::isfinite(arrays.texcoords[i].x) || !std::isfinite(arrays.texcoords[i].y))
            throw fileError(name, "vertex " + std::to_string(i) + " has a non-finite texture coordinate (NaN or inf)");
    for (std::size_t i = 0; i < arrays.positions.size(); ++i)
        if (!finite(arrays.positions[i]))
            throw fileError(name, "vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or inf)");
    if (!arrays.materialSlots.empty() && arrays.materialSlots.size() != arrays.triangles.size())
        throw fileError(name, "has " + count(arrays.materialSlots.size(), "material slots") + " for " + count(arrays.triangles.size(), "triangles") +
                                  " (give one per triangle, or none)");
    for (std::size_t i = 0; i < arrays.materialSlots.size(); ++i)
        if (arrays.materialSlots[i] >= kMaxMaterialSlots)
            throw fileError(name, "triangle " + std::to_string(i) + " has material slot " + std::to_string(arrays.materialSlots[i]) +
                                      "; slots run from 0 to " + std::to_string(kMaxMaterialSlots - 1));
    const std::size_t vertices = arrays.positions.size();
    for (std::size_t i = 0; i < arrays.triangles.size(); ++i) {
        const glm::uvec3 t = arrays.triangles[i];
        if (t.x >= vertices || t.y >= vertices || t.z >= vertices)
            throw fileError(name, "triangle " + std::to_string(i) + " references a vertex past the last (" + count(vertices, "vertices") + ")");
    }

    // Zero-area triangles can never be hit and have no normal; they are dropped and counted. The
    // test is faceNormal()'s: the cross product in double when float's would overflow or
    // underflow, so a triangle 1e10 across or 1e-8 across keeps its area and its normal.
    // The slots move with their triangles.
    std::vector<glm::uvec3>& tris = arrays.triangles;
    std::vector<std::uint32_t>& slots = arrays.materialSlots;
    // The test runs in parallel; the rare mesh with zero-area triangles is then compacted in order.
    const std::size_t zeroArea = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, tris.size(), 1 << 14), std::size_t(0),
        [&](const tbb::blocked_range<std::size_t>& range, std::size_t found) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) found += isZeroArea(arrays.positions, tris[i]);
            return found;
        },
        [](std::size_t a, std::size_t b) { return a + b; });
    const std::size_t degenerate = input.repeatedIndexTriangles + zeroArea;
    std::size_t kept = tris.size();
    if (zeroArea > 0) {
        kept = 0;
        for (std::size_t i = 0; i < tris.size(); ++i) {
            if (isZeroArea(arrays.positions, tris[i])) continue;
            if (!slots.empty()) slots[kept] = slots[i];
            tris[kept++] = tris[i];
        }
    }
    tris.resize(kept);
    tris.shrink_to_fit();
    if (!slots.empty()) slots.resize(kept);
    mesh->stats.droppedDegenerate = degenerate;
    if (tris.empty()) throw fileError(name, "has no triangle with non-zero area (" + count(degenerate, "degenerate dropped") + ")");
    if (degenerate > 0) result.warnings.push_back(name + ": dropped " + count(degenerate, "zero-area triangles"));
    result.readSeconds = secondsSince(input.readStart);

    const auto normalStart = std::chrono::steady_clock::now();
    takeNormals(arrays, name, options, input, *mesh, result);
    mesh->positions = std::move(arrays.positions);
    mesh->triangles = std::move(tris);
    // All slot 0 says no more than no slots, and the back ends take their fast path for the latter.
    if (std::any_of(slots.begin(), slots.end(), [](std::uint32_t s) { return s != 0; })) mesh->materialSlots = std::move(slots);
    mesh->materialNames = std::move(arrays.materialNames);
    mesh->texcoords = std::move(arrays.texcoords);
    if (!arrays.fileMaterials.empty() && arrays.fileMaterials.size() < mesh->slotCount())
        throw fileError(name, "defines " + count(arrays.fileMaterials.size(), "materials") + " for " + count(mesh->slotCount(), "material slots"));
    mesh->fileMaterials = std::move(arrays.fileMaterials);
    if (options.flipNormals) {
        for (glm::uvec3& t : mesh->triangles) std::swap(t.y, t.z);
        for (glm::vec3& n : mesh->normals) n = -n;
        mesh->stats.normalsFlipped = true;
    }
    result.normalSeconds = secondsSince(normalStart);

    const TopologySummary topology = summarizeTopology(mesh->positions, mesh->triangles);
    mesh->stats.nonManifoldEdges = topology.nonManifoldEdges;
    mesh->stats.closed = topology.closed;
    mesh->stats.signedVolume = topology.signedVolume;
    if (topology.nonManifoldEdges > 0)
        result.warnings.push_back(name + ": " + count(topology.nonManifoldEdges, "non-manifold edges") +
                                  " (shared by more than two triangles); kept as they are");
    if (topology.closed) {
        const double orientation = topology.signedVolume * normalWindingAgreement(*mesh);
        if (orientation < 0.0)
            result.warnings.push_back(name + ": closed mesh whose normals point inward; the seed shader renders it black "
                                      "(use --flip-normals)");
    }
    result.mesh = std::move(mesh);
    return result;
}

LoadedMesh meshFromArrays(MeshArrays arrays, const std::string& name, const MeshLoadOptions& options) {
    return finishMesh(std::move(arrays), name, options, MeshInput{});
}

}  // namespace celray
