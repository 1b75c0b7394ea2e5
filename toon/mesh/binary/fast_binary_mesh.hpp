#pragma once
// Private to toon/mesh: the fast path for the formats large meshes come in, binary PLY (either
// byte order) and binary STL. The file is mapped, its elements of fixed size are read in parallel
// straight into the flat arrays, and the result is bit for bit what OpenMesh's readers and the
// importer make of the same file (tests/toon/fast_binary_mesh_test.cpp compares them).
//
// The fast path takes only files it reads exactly as the readers do; anything else (ASCII files,
// vertex lists, a truncated file, an index out of range, a NaN in an STL corner) comes back as
// nullopt and goes the readers' way, whose checks name the problem in the same words as always.
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

#include <celray/mesh_loader.hpp>

namespace celray {

struct FastMeshArrays {
    MeshArrays arrays;
    std::size_t faces = 0;                   // as the file has them
    std::size_t repeatedIndexTriangles = 0;  // fan triangles dropped for a repeated corner
};

std::optional<FastMeshArrays> readBinaryPlyFast(const char* data, std::size_t size);
std::optional<FastMeshArrays> readBinaryStlFast(const char* data, std::size_t size);

// The whole fast load of a file with extension `extension` (".ply", ".stl"), finished as every
// mesh is; nullopt where the fast path does not take the file.
std::optional<LoadedMesh> loadBinaryMeshFast(const std::string& path, const std::string& extension, const MeshLoadOptions& options,
                                             std::chrono::steady_clock::time_point start);

// The readers' path alone, past the fast one (the tests compare the two).
LoadedMesh loadMeshThroughReaders(const std::string& path, const MeshLoadOptions& options);

}  // namespace celray
