#pragma once
// celray's OBJ reader: the file's bytes (mapped, never copied) parsed in parallel into the flat
// arrays the back ends take. Each face corner is a (position, texture coordinate, normal) triple;
// a position becomes several vertices only where its corners differ, so a flat-shaded cube written
// with 8 "v" and 6 "vn" keeps its hard edges (24 vertices) while a smooth mesh keeps one vertex per
// position. An OBJ without "vt" and "vn" gives exactly the arrays OpenMesh's reader gave: one
// vertex per "v" line, polygons fan-triangulated after repeated corners are dropped.
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include <celray/mesh_loader.hpp>

namespace celray {

struct ObjContents {
    // positions, normals and texcoords (per vertex, or empty), triangles, materialSlots and
    // materialNames (empty when the file has no "usemtl"); fileMaterials is left to the MTL step.
    MeshArrays arrays;
    std::vector<std::string> materialLibraries;  // "mtllib" arguments as written, in file order
    std::size_t faces = 0;                       // faces with at least three distinct corners
    std::size_t repeatedIndexTriangles = 0;      // faces left with fewer than three corners
    // The normals were computed here from the unsplit positions (the file has no normals and its
    // texture coordinates split vertices): smooth across texture seams, as the faces are.
    bool normalsComputed = false;
    // Each vertex's "v" line (0-based) where face corners split positions into several vertices;
    // empty where no position is split.
    std::vector<std::uint32_t> positionOfVertex;
    std::vector<std::string> warnings;  // each starts with `name`
};

// Work is split at line ends into pieces of about this many bytes; the split depends on the bytes
// alone, so the result is identical for any thread count.
constexpr std::size_t kObjChunkBytes = std::size_t(1) << 20;

// `name` starts every message. Throws Error("<name>: line N: <what is wrong>") for the first
// problem in the file: a number that is not one, a non-finite coordinate, an index out of range,
// a malformed face corner, more elements than 32-bit indices can number.
ObjContents parseObj(const char* data, std::size_t size, const std::string& name, std::size_t chunkBytes = kObjChunkBytes);

// The file mapped and parsed, its MTL materials read (warnings, never failures), then finishMesh.
LoadedMesh loadObjMesh(const std::string& path, const MeshLoadOptions& options, std::chrono::steady_clock::time_point start);

}  // namespace celray
