// libFuzzer target for celray's OBJ reader and its MTL step. The input is an OBJ, then optionally
// a NUL byte and an MTL file. The OBJ bytes are parsed in place twice, cut into 64-byte and into
// 1 MiB chunks, which must give the same arrays or the same error (the parallel split may never
// show); then the OBJ and the MTL are written as f.obj and f.mtl in a folder of their own and
// loaded through loadMesh (mtllib, usemtl slots, finishMesh), and the MTL text alone through
// tinyobjloader's reader as celray calls it. Every input must load or end in celray::Error.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <sys/stat.h>

#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include "toon/mesh/obj/obj_materials.hpp"
#include "toon/mesh/obj/obj_parse.hpp"

namespace {

[[noreturn]] void violated(const char* what) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// The parsed arrays, or the error text, as one comparable result.
struct Outcome {
    celray::ObjContents contents;
    std::string error;
};

Outcome parse(const char* data, std::size_t size, std::size_t chunk) {
    Outcome out;
    try {
        out.contents = celray::parseObj(data, size, "f.obj", chunk);
    } catch (const celray::Error& e) {
        out.error = e.what();
    }
    return out;
}

std::string folder() {
    const char* tmp = std::getenv("TMPDIR");
    const std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/celray-fuzz-obj-" + std::to_string(::getpid());
    ::mkdir(path.c_str(), 0700);
    return path;
}

void write(const std::string& path, const char* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return;
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
    const char* data = reinterpret_cast<const char*>(bytes);
    const void* nul = std::memchr(data, '\0', size);
    const std::size_t objSize = nul ? std::size_t(static_cast<const char*>(nul) - data) : size;
    const char* mtl = nul ? data + objSize + 1 : data + size;
    const std::size_t mtlSize = std::size_t(data + size - mtl);

    const Outcome small = parse(data, objSize, 64), large = parse(data, objSize, celray::kObjChunkBytes);
    if (small.error != large.error) violated("the same error for any chunk size");
    const celray::MeshArrays& a = small.contents.arrays;
    const celray::MeshArrays& b = large.contents.arrays;
    if (!sameBytes(a.positions, b.positions) || !sameBytes(a.normals, b.normals) || !sameBytes(a.texcoords, b.texcoords) ||
        !sameBytes(a.triangles, b.triangles) || !sameBytes(a.materialSlots, b.materialSlots) || a.materialNames != b.materialNames)
        violated("the same arrays for any chunk size");
    for (const glm::uvec3& t : a.triangles)
        if (t.x >= a.positions.size() || t.y >= a.positions.size() || t.z >= a.positions.size()) violated("indices in range");
    if (!a.normals.empty() && a.normals.size() != a.positions.size()) violated("one normal per vertex");
    if (!a.texcoords.empty() && a.texcoords.size() != a.positions.size()) violated("one texture coordinate per vertex");

    celray::NamedMaterials known;
    celray::readMtlText(std::string(mtl, mtlSize), "", known);
    if (known.names.size() != known.materials.size()) violated("a material per name");
    for (const celray::Material& m : known.materials)
        if (!std::isfinite(m.diffuseColor.r) || !std::isfinite(m.opacity) || m.opacity < 0.0f || m.opacity > 1.0f) violated("usable material values");

    const std::string dir = folder();
    write(dir + "/f.obj", data, objSize);
    write(dir + "/f.mtl", mtl, mtlSize);
    try {
        const celray::LoadedMesh loaded = celray::loadMesh(dir + "/f.obj");
        const celray::TriangleMesh& mesh = *loaded.mesh;
        if (mesh.normals.size() != mesh.positions.size()) violated("one normal per vertex after loading");
        if (!mesh.fileMaterials.empty() && mesh.fileMaterials.size() < mesh.slotCount()) violated("a file material per slot");
    } catch (const celray::Error&) {
    }
    std::remove((dir + "/f.obj").c_str());
    std::remove((dir + "/f.mtl").c_str());
    return 0;
}
