#include <celray/mesh_loader.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <celray/error.hpp>
#include "toon/base/input_file.hpp"
#include "toon/mesh/binary/fast_binary_mesh.hpp"
#include "toon/mesh/gltf/gltf_content.hpp"
#include "toon/mesh/openmesh/mesh_file_check.hpp"
#include "toon/mesh/repair/mesh_finish.hpp"
#include "toon/mesh/obj/obj_parse.hpp"
#include "toon/base/timing.hpp"
#include "toon/base/paths.hpp"

namespace celray {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::EdgeHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4uc;
using OpenMesh::Vec4f;
using Status = OpenMesh::Attributes::StatusInfo;

// Receives what an OpenMesh reader parses and keeps only what rendering needs: positions, vertex
// normals and fan-triangulated faces. Everything else the readers offer is ignored.
class FlatImporter final : public OpenMesh::IO::BaseImporter {
public:
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<unsigned char> hasNormal;
    std::vector<glm::vec2> texcoords;  // per vertex, where the reader gives them (an STOFF file)
    std::vector<unsigned char> hasTexcoord;
    std::vector<glm::uvec3> triangles;
    // The file's face slots (from the structure walk) become one slot per triangle as faces are cut.
    const std::vector<std::uint32_t>* slotOfFace = nullptr;
    std::vector<std::uint32_t> materialSlots;
    std::size_t faces = 0;
    std::size_t repeatedIndexTriangles = 0;
    std::string error;  // first structural problem seen; the reader cannot be stopped, so it is kept
    // Every vertex and face takes at least a byte of the file. A reader that produces more is
    // looping on a count the file does not back; throwing is the only way to stop it.
    std::size_t limit = SIZE_MAX;

    VertexHandle add_vertex(const Vec3f& p) override {
        if (positions.size() >= limit) throw std::length_error("the reader produced more vertices than the file can hold");
        positions.emplace_back(p[0], p[1], p[2]);
        return VertexHandle(int(positions.size() - 1));
    }
    VertexHandle add_vertex() override { return add_vertex(Vec3f(0.0f, 0.0f, 0.0f)); }
    HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }

    FaceHandle add_face(const VHandles& ids) override {
        if (faces >= limit) throw std::length_error("the reader produced more faces than the file can hold");
        const int n = int(ids.size());
        for (const VertexHandle& v : ids) {
            if (!v.is_valid() || std::size_t(v.idx()) >= positions.size()) {
                // PLY and OFF number faces and vertices from 0, so these are the file's own numbers
                if (error.empty())
                    error = "face " + std::to_string(faces) + " (counting from 0) references vertex " + std::to_string(v.idx()) +
                            ", but the file has " + std::to_string(positions.size()) + " vertices" +
                            (positions.empty() ? "" : " (0 to " + std::to_string(positions.size() - 1) + ")");
                ++faces;
                return FaceHandle();
            }
        }
        if (n < 3) {  // readers pass on faces they reduced to fewer than three corners
            ++repeatedIndexTriangles;
            ++faces;
            return FaceHandle();
        }
        // Fan triangulation, as OpenMesh's own triangulate() does for a polygon.
        for (int k = 1; k + 1 < n; ++k) {
            const glm::uvec3 t(ids[0].idx(), ids[k].idx(), ids[k + 1].idx());
            if (t.x == t.y || t.y == t.z || t.x == t.z) {
                ++repeatedIndexTriangles;
                continue;
            }
            triangles.push_back(t);
            if (slotOfFace) materialSlots.push_back(faces < slotOfFace->size() ? (*slotOfFace)[faces] : 0u);
        }
        return FaceHandle(int(faces++));
    }
    FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }

    void set_point(VertexHandle v, const Vec3f& p) override {
        if (inRange(v)) positions[v.idx()] = glm::vec3(p[0], p[1], p[2]);
    }
    void set_normal(VertexHandle v, const Vec3f& n) override {
        if (!inRange(v)) return;
        // Readers set a vertex's normal right after adding the vertex: append without a resize.
        if (normals.size() + 1 == positions.size() && std::size_t(v.idx()) == normals.size()) {
            normals.emplace_back(n[0], n[1], n[2]);
            hasNormal.push_back(1);
            return;
        }
        if (normals.size() < positions.size()) {
            normals.resize(positions.size(), glm::vec3(0.0f));
            hasNormal.resize(positions.size(), 0);
        }
        normals[v.idx()] = glm::vec3(n[0], n[1], n[2]);
        hasNormal[v.idx()] = 1;
    }
    void set_normal(VertexHandle v, const Vec3d& n) override { set_normal(v, Vec3f(n)); }

    void reserve(unsigned int nV, unsigned int, unsigned int nF) override {
        // Headers can lie; cap what a header alone may make us allocate.
        positions.reserve(std::min(nV, 1u << 26));
        triangles.reserve(std::min(nF, 1u << 26));
        // Address space only until written; saves regrowing copies when the file has normals.
        normals.reserve(std::min(nV, 1u << 26));
        hasNormal.reserve(std::min(nV, 1u << 26));
    }
    size_t n_vertices() const override { return positions.size(); }
    size_t n_faces() const override { return faces; }
    size_t n_edges() const override { return 0; }

    // Attributes celray does not render.
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
    void set_face_texindex(FaceHandle, int) override {}
    void set_halfedge(VertexHandle, HalfedgeHandle) override {}
    void set_color(VertexHandle, const Vec3uc&) override {}
    void set_color(VertexHandle, const Vec4uc&) override {}
    void set_color(VertexHandle, const Vec3f&) override {}
    void set_color(VertexHandle, const Vec4f&) override {}
    void set_texcoord(VertexHandle v, const Vec2f& t) override {
        if (!inRange(v)) return;
        if (texcoords.size() < positions.size()) {
            texcoords.resize(positions.size(), glm::vec2(0.0f));
            hasTexcoord.resize(positions.size(), 0);
        }
        texcoords[v.idx()] = glm::vec2(t[0], t[1]);
        hasTexcoord[v.idx()] = 1;
    }
    void set_status(VertexHandle, const Status&) override {}
    void set_next(HalfedgeHandle, HalfedgeHandle) override {}
    void set_face(HalfedgeHandle, FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
    void set_texcoord(VertexHandle, const Vec3f&) override {}
    void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
    void set_status(HalfedgeHandle, const Status&) override {}
    void set_color(EdgeHandle, const Vec3uc&) override {}
    void set_color(EdgeHandle, const Vec4uc&) override {}
    void set_color(EdgeHandle, const Vec3f&) override {}
    void set_color(EdgeHandle, const Vec4f&) override {}
    void set_status(EdgeHandle, const Status&) override {}
    void set_normal(FaceHandle, const Vec3f&) override {}
    void set_normal(FaceHandle, const Vec3d&) override {}
    void set_color(FaceHandle, const Vec3uc&) override {}
    void set_color(FaceHandle, const Vec4uc&) override {}
    void set_color(FaceHandle, const Vec3f&) override {}
    void set_color(FaceHandle, const Vec4f&) override {}
    void set_status(FaceHandle, const Status&) override {}
    void add_texture_information(int, std::string) override {}

private:
    bool inRange(VertexHandle v) const { return v.is_valid() && std::size_t(v.idx()) < positions.size(); }
};



std::string count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }


// Some reader messages bypass omerr() and go straight to std::cerr; muted for the length of a read
// (celray writes nothing to std::cerr itself; the command line uses stdio).
class MutedCerr {
public:
    MutedCerr() : saved_(std::cerr.rdbuf(nullptr)) {}
    ~MutedCerr() { std::cerr.rdbuf(saved_); }  // rdbuf() also clears the bad state writes left
    MutedCerr(const MutedCerr&) = delete;
    MutedCerr& operator=(const MutedCerr&) = delete;

private:
    std::streambuf* saved_;
};

// OpenMesh's readers print to their own streams; celray reports problems itself, once.
void silenceOpenMesh() {
    static std::once_flag once;
    std::call_once(once, [] {
        omerr().disable();
        omlog().disable();
        omout().disable();
    });
}

// The readers' path, after the checks every path shares (below).
LoadedMesh loadMeshThroughReaders(const std::string& path, const MeshLoadOptions& options, std::chrono::steady_clock::time_point start);

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
    static const std::vector<std::string> extensions = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"};
    return extensions;
}

bool isMeshFile(const std::string& path) {
    const auto& exts = supportedMeshExtensions();
    return std::find(exts.begin(), exts.end(), lowerExtension(path)) != exts.end();
}

bool isGltfFile(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".gltf" || ext == ".glb";
}

LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    requireReadableFile(path, "mesh");
    if (!isMeshFile(path))
        throw fileError(path, "unknown mesh format \"" + lowerExtension(path) + "\" (celray reads .obj, .ply, .off, .stl, .gltf, .glb)");
    // Binary PLY and STL: mapped and read in parallel (fast_binary_mesh.hpp); the rest, and any
    // file the fast path does not take, through OpenMesh's readers.
    if (std::optional<LoadedMesh> fast = loadBinaryMeshFast(path, lowerExtension(path), options, start)) return std::move(*fast);
    return loadMeshThroughReaders(path, options, start);
}

LoadedMesh loadMeshThroughReaders(const std::string& path, const MeshLoadOptions& options) {
    requireReadableFile(path, "mesh");
    if (!isMeshFile(path))
        throw fileError(path, "unknown mesh format \"" + lowerExtension(path) + "\" (celray reads .obj, .ply, .off, .stl, .gltf, .glb)");
    return loadMeshThroughReaders(path, options, std::chrono::steady_clock::now());
}

namespace {

LoadedMesh loadMeshThroughReaders(const std::string& path, const MeshLoadOptions& options, std::chrono::steady_clock::time_point start) {
    silenceOpenMesh();

    // OBJ has celray's own reader (per-corner normals, texture coordinates, MTL materials).
    if (lowerExtension(path) == ".obj") return loadObjMesh(path, options, start);

    if (isGltfFile(path)) {
        // The whole glTF scene in the file's coordinates, one slot per glTF material.
        GltfContent content = readGltfContent(path);
        MeshInput input;
        input.readStart = start;
        LoadedMesh loaded = finishMesh(flattenGltf(content), path, options, input);
        loaded.warnings.insert(loaded.warnings.begin(), content.warnings.begin(), content.warnings.end());
        return loaded;
    }
    // Refuses files whose declared counts the readers would loop or allocate on without bound.
    MeshFileExtras extras;
    const std::string replacement = checkMeshFileStructure(path, lowerExtension(path), &extras);

    FlatImporter importer;
    if (!extras.slotOfFace.empty()) importer.slotOfFace = &extras.slotOfFace;
    {
        std::error_code ec;
        const auto bytes = std::filesystem::file_size(path, ec);
        if (!ec) importer.limit = std::size_t(bytes) + 16;
    }
    OpenMesh::IO::Options readOptions = OpenMesh::IO::Options::VertexNormal;
    // Per-vertex texture coordinates from OFF's "ST" vertices; OBJ has a reader of its own for them, PLY
    // gets them from the fast binary path or, for ASCII, from the structure walk.
    if (lowerExtension(path) == ".off") readOptions += OpenMesh::IO::Options::VertexTexCoord;
    bool ok = false;
    try {
        // OpenMesh's readers are singletons that keep parse state in members: one read at a time.
        static std::mutex readerMutex;
        std::lock_guard<std::mutex> lock(readerMutex);
        const MutedCerr muted;
        if (replacement.empty()) {
            ok = OpenMesh::IO::IOManager().read(path, importer, readOptions);
        } else {
            std::istringstream bytes(replacement, std::ios::binary);
            importer.limit = replacement.size() + 16;
            ok = OpenMesh::IO::IOManager().read(bytes, lowerExtension(path), importer, readOptions);
        }
    } catch (const std::exception& e) {
        throw fileError(path, std::string("mesh reader failed: ") + e.what());
    }
    if (!ok) throw fileError(path, "not a readable " + lowerExtension(path).substr(1) + " mesh (the reader rejected it)");
    if (!importer.error.empty()) throw fileError(path, importer.error);

    if (importer.positions.empty()) throw fileError(path, "the mesh is empty (no vertices)");
    if (importer.faces == 0)
        throw fileError(path, "has " + count(importer.positions.size(), "vertices") + " but no faces (points or lines only)");
    const bool fileHasNormals = readOptions.check(OpenMesh::IO::Options::VertexNormal) &&
                                importer.hasNormal.size() == importer.positions.size() &&
                                std::all_of(importer.hasNormal.begin(), importer.hasNormal.end(), [](unsigned char h) { return h != 0; });
    MeshArrays arrays;
    arrays.positions = std::move(importer.positions);
    arrays.triangles = std::move(importer.triangles);
    if (fileHasNormals) arrays.normals = std::move(importer.normals);
    if (readOptions.check(OpenMesh::IO::Options::VertexTexCoord) && importer.hasTexcoord.size() == arrays.positions.size() &&
        std::all_of(importer.hasTexcoord.begin(), importer.hasTexcoord.end(), [](unsigned char h) { return h != 0; }))
        arrays.texcoords = std::move(importer.texcoords);
    else if (extras.texcoords.size() == arrays.positions.size())
        arrays.texcoords = std::move(extras.texcoords);  // an ASCII PLY's, from the walk
    // The walk and the reader must have seen the same faces, or the slots would land on the wrong ones.
    if (importer.slotOfFace && extras.slotOfFace.size() != importer.faces)
        throw fileError(path, "the file lists " + count(extras.slotOfFace.size(), "faces with a material") + " but the reader made " +
                                  count(importer.faces, "faces") + "; the material slots cannot be matched to faces");
    arrays.materialSlots = std::move(importer.materialSlots);
    arrays.materialNames = std::move(extras.names);
    MeshInput input;
    input.faces = importer.faces;
    input.repeatedIndexTriangles = importer.repeatedIndexTriangles;
    input.readStart = start;
    return finishMesh(std::move(arrays), path, options, input);
}

}  // namespace

}  // namespace celray
