#include "toon/mesh/repair/mesh_finish.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <celray/error.hpp>
#include "toon/base/timing.hpp"
#include "toon/mesh/repair/mesh_topology.hpp"
#include "toon/mesh/repair/mesh_weld.hpp"
#include "toon/mesh/repair/normal_smoothing.hpp"
#include "toon/mesh/repair/smooth_normals.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"

namespace celray {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

// The first index below n for which bad(i) holds, or n. Searched in parallel; the smallest such
// index wins, so the message names the same element for any thread count.
template <typename Bad>
std::size_t firstWhere(std::size_t n, Bad bad) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 1 << 14), n,
        [&](const tbb::blocked_range<std::size_t>& range, std::size_t found) {
            if (found <= range.begin()) return found;  // nothing here can come first
            for (std::size_t i = range.begin(); i != range.end(); ++i)
                if (bad(i)) return std::min(found, i);
            return found;
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
}

bool isZeroArea(const std::vector<glm::vec3>& positions, const glm::uvec3& t) {
    const glm::vec3 &p0 = positions[t.x], &p1 = positions[t.y], &p2 = positions[t.z];
    // faceNormal()'s own float test without its division: a triangle that passes it has a unit
    // normal. Only the others need the whole function (its double fallback).
    const glm::vec3 n = glm::cross(p2 - p1, p0 - p1);
    const float len = std::sqrt(glm::dot(n, n));
    if (len > 1e-30f && std::isfinite(len)) return false;
    return faceNormal(p0, p1, p2) == glm::vec3(0.0f);
}

// Whether the file's normals are kept: bit for bit where they are unit length, renormalised where
// scaled. False (and arrays.normals cleared) when there are none, when they are to be recomputed or
// auto-smoothed, or when one is broken (then all are recomputed from the faces).
bool keepFileNormals(std::vector<glm::vec3>& normals, const std::string& name, const MeshLoadOptions& options, TriangleMesh& mesh,
                     LoadedMesh& result) {
    if (normals.empty() || options.recomputeNormals || options.smoothAngle) {
        normals.clear();
        return false;
    }
    // Each normal is checked and rescaled on its own, in parallel; the counts are integers.
    struct Repairs {
        std::size_t broken = 0, rescaled = 0;
    };
    const Repairs repairs = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, normals.size(), 1 << 14), Repairs{},
        [&](const tbb::blocked_range<std::size_t>& range, Repairs found) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                glm::vec3& n = normals[i];
                const float len = finite(n) ? std::sqrt(glm::dot(n, n)) : 0.0f;
                if (!(len > 0.0f) || !std::isfinite(len)) {
                    ++found.broken;
                    continue;
                }
                if (std::fabs(len - 1.0f) > 1e-3f) {
                    ++found.rescaled;
                    n /= len;
                }
            }
            return found;
        },
        [](Repairs a, const Repairs& b) {
            a.broken += b.broken;
            a.rescaled += b.rescaled;
            return a;
        });
    const std::size_t broken = repairs.broken, rescaled = repairs.rescaled;
    if (broken > 0) {
        result.warnings.push_back(name + ": " + count(broken, "vertex normals") +
                                  " in the file are zero or non-finite; all normals recomputed from the faces");
        mesh.stats.repairedNormals = broken;
        normals.clear();
        return false;
    }
    if (rescaled > 0)
        result.warnings.push_back(name + ": " + count(rescaled, "vertex normals") + " in the file were not unit length; renormalised");
    mesh.stats.repairedNormals = rescaled;
    mesh.stats.normalsFromFile = true;
    return true;
}

// The normals of a mesh whose positions and triangles are final (no weld, no auto smooth):
// `normals` are the file's or the reader's, or empty.
void takeNormalsOfFinalGeometry(std::vector<glm::vec3>& normals, const std::vector<glm::vec3>& positions,
                                const std::vector<glm::uvec3>& triangles, const std::string& name, const MeshLoadOptions& options,
                                const MeshInput& input, TriangleMesh& mesh, LoadedMesh& result) {
    // Normals the reader computed itself (an OBJ's faces without "vn", split at its corners) are
    // not the file's: kept as they are unless they are to be recomputed.
    if (input.normalsComputed && !normals.empty()) {
        if (!options.recomputeNormals) {
            mesh.normals = std::move(normals);
            return;
        }
        normals.clear();
    }
    if (keepFileNormals(normals, name, options, mesh, result))
        mesh.normals = std::move(normals);
    else if (input.positionOfVertex)
        mesh.normals = computePositionNormals(positions, triangles, *input.positionOfVertex);
    else
        mesh.normals = computeVertexNormals(positions, triangles);
}

// The weld and the normals, in that order: a weld changes which faces share a vertex, so normals
// computed or smoothed afterwards see the welded surface.
void takeNormals(MeshArrays& arrays, const std::string& name, const MeshLoadOptions& options, const MeshInput& input,
                 TriangleMesh& mesh, LoadedMesh& result) {
    if (!options.weld && !options.smoothAngle)
        return takeNormalsOfFinalGeometry(arrays.normals, arrays.positions, arrays.triangles, name, options, input, mesh, result);
    if (input.normalsComputed) arrays.normals.clear();  // welded or smoothed: made again from the new surface
    const bool fileNormals = keepFileNormals(arrays.normals, name, options, mesh, result);
    if (options.weld) weldMeshVertices(arrays, fileNormals);
    if (options.smoothAngle)
        // Welded by position alone (no texture coordinates, no file normals to keep apart), the
        // positions are distinct and auto smooth need not weld them again.
        autoSmoothNormals(arrays, *options.smoothAngle, SmoothFanBuilder::Fastest,
                          options.weld && arrays.texcoords.empty() && !fileNormals);
    else if (!fileNormals && !arrays.texcoords.empty())
        arrays.normals = normalsAcrossSeams(arrays.positions, arrays.triangles);
    else if (!fileNormals)
        arrays.normals = computeVertexNormals(arrays.positions, arrays.triangles);
    mesh.normals = std::move(arrays.normals);
}

// The topology summary and the warnings it gives; needs the normals (the winding check).
void summarizeMesh(TriangleMesh& mesh, const std::string& name, LoadedMesh& result) {
    const TopologySummary topology = summarizeTopology(mesh.positions, mesh.triangles);
    mesh.stats.nonManifoldEdges = topology.nonManifoldEdges;
    mesh.stats.closed = topology.closed;
    mesh.stats.signedVolume = topology.signedVolume;
    if (topology.nonManifoldEdges > 0)
        result.warnings.push_back(name + ": " + count(topology.nonManifoldEdges, "non-manifold edges") +
                                  " (shared by more than two triangles); kept as they are");
    if (topology.closed) {
        const double orientation = topology.signedVolume * normalWindingAgreement(mesh);
        if (orientation < 0.0)
            result.warnings.push_back(name + ": closed mesh whose normals point inward; the seed shader renders it black "
                                      "(use --flip-normals)");
    }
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
    if (options.smoothNormals < 0 || options.smoothNormals > kMaxNormalSmoothingSteps)
        throw fileError(name, "normal smoothing of " + std::to_string(options.smoothNormals) + " steps: expected 0 to " +
                                  std::to_string(kMaxNormalSmoothingSteps));
    if (arrays.positions.empty()) throw fileError(name, "the mesh is empty (no vertices)");
    if (arrays.triangles.empty() && input.repeatedIndexTriangles == 0)
        throw fileError(name, "has " + count(arrays.positions.size(), "vertices") + " but no triangles");
    if (!arrays.normals.empty() && arrays.normals.size() != arrays.positions.size())
        throw fileError(name, "has " + count(arrays.normals.size(), "normals") + " for " + count(arrays.positions.size(), "vertices") +
                                  " (give one per vertex, or none)");
    if (!arrays.texcoords.empty() && arrays.texcoords.size() != arrays.positions.size())
        throw fileError(name, "has " + count(arrays.texcoords.size(), "texture coordinates") + " for " + count(arrays.positions.size(), "vertices") +
                                  " (give one per vertex, or none)");
    // The per-element checks run in parallel and name the first element that fails.
    const std::vector<glm::vec2>& uv = arrays.texcoords;
    if (const std::size_t i = firstWhere(uv.size(), [&](std::size_t k) { return !std::isfinite(uv[k].x) || !std::isfinite(uv[k].y); });
        i != uv.size())
        throw fileError(name, "vertex " + std::to_string(i) + " has a non-finite texture coordinate (NaN or inf)");
    const std::vector<glm::vec3>& positions = arrays.positions;
    if (const std::size_t i = firstWhere(positions.size(), [&](std::size_t k) { return !finite(positions[k]); }); i != positions.size())
        throw fileError(name, "vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or inf)");
    if (!arrays.materialSlots.empty() && arrays.materialSlots.size() != arrays.triangles.size())
        throw fileError(name, "has " + count(arrays.materialSlots.size(), "material slots") + " for " + count(arrays.triangles.size(), "triangles") +
                                  " (give one per triangle, or none)");
    const std::vector<std::uint32_t>& slotOf = arrays.materialSlots;
    if (const std::size_t i = firstWhere(slotOf.size(), [&](std::size_t k) { return slotOf[k] >= kMaxMaterialSlots; }); i != slotOf.size())
        throw fileError(name, "triangle " + std::to_string(i) + " has material slot " + std::to_string(slotOf[i]) + "; slots run from 0 to " +
                                  std::to_string(kMaxMaterialSlots - 1));
    const std::size_t vertices = arrays.positions.size();
    const std::vector<glm::uvec3>& corners = arrays.triangles;
    auto pastTheLast = [&](std::size_t k) {
        const glm::uvec3& t = corners[k];
        return t.x >= vertices || t.y >= vertices || t.z >= vertices;
    };
    if (const std::size_t i = firstWhere(corners.size(), pastTheLast); i != corners.size())
        throw fileError(name, "triangle " + std::to_string(i) + " references a vertex past the last (" + count(vertices, "vertices") + ")");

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

    // Deferred, the normals and the summary wait for completeMeshAnalysis(), the positions and
    // triangles being final now; not where the normals step changes them (weld, auto smooth) or
    // the flip must follow it.
    const bool deferred = options.deferAnalysis && !options.weld && !options.smoothAngle && !options.smoothNormals && !options.flipNormals;
    const auto normalStart = std::chrono::steady_clock::now();
    if (!deferred) takeNormals(arrays, name, options, input, *mesh, result);
    mesh->positions = std::move(arrays.positions);
    mesh->triangles = std::move(tris);
    if (!deferred) smoothShadingNormals(mesh->normals, mesh->triangles, options.smoothNormals);
    // All slot 0 says no more than no slots, and the back ends take their fast path for the latter.
    if (std::any_of(slots.begin(), slots.end(), [](std::uint32_t s) { return s != 0; })) mesh->materialSlots = std::move(slots);
    mesh->materialNames = std::move(arrays.materialNames);
    mesh->texcoords = std::move(arrays.texcoords);
    if (!arrays.fileMaterials.empty() && arrays.fileMaterials.size() < mesh->slotCount())
        throw fileError(name, "defines " + count(arrays.fileMaterials.size(), "materials") + " for " + count(mesh->slotCount(), "material slots"));
    mesh->fileMaterials = std::move(arrays.fileMaterials);
    if (options.flipNormals) {
        std::vector<glm::uvec3>& flipped = mesh->triangles;
        std::vector<glm::vec3>& reversed = mesh->normals;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, std::max(flipped.size(), reversed.size()), 1 << 14), [&](const auto& range) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                if (i < flipped.size()) std::swap(flipped[i].y, flipped[i].z);
                if (i < reversed.size()) reversed[i] = -reversed[i];
            }
        });
        mesh->stats.normalsFlipped = true;
    }
    result.mesh = std::move(mesh);
    if (deferred) {
        result.pendingAnalysis = [normals = std::move(arrays.normals), name, options, input](LoadedMesh& loaded) mutable {
            const auto start = std::chrono::steady_clock::now();
            TriangleMesh& m = *loaded.mesh;
            takeNormalsOfFinalGeometry(normals, m.positions, m.triangles, name, options, input, m, loaded);
            loaded.normalSeconds = secondsSince(start);
            summarizeMesh(m, name, loaded);
        };
        return result;
    }
    result.normalSeconds = secondsSince(normalStart);
    summarizeMesh(*result.mesh, name, result);
    return result;
}

void completeMeshAnalysis(LoadedMesh& loaded) {
    if (!loaded.pendingAnalysis) return;
    const std::function<void(LoadedMesh&)> analysis = std::move(loaded.pendingAnalysis);
    loaded.pendingAnalysis = nullptr;
    analysis(loaded);
}

LoadedMesh meshFromArrays(MeshArrays arrays, const std::string& name, const MeshLoadOptions& options) {
    return finishMesh(std::move(arrays), name, options, MeshInput{});
}

}  // namespace celray
