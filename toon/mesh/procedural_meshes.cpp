#include <celray/procedural_meshes.hpp>

#include <limits>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <unistd.h>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"

namespace celray {

namespace {
constexpr float kPi = 3.14159265358979323846f;

void finish(TriangleMesh& mesh, const char* name) {
    mesh.source = name;
    mesh.stats.inputVertices = mesh.positions.size();
    mesh.stats.inputFaces = mesh.triangles.size();
}
}  // namespace

TriangleMesh makeSphere(const glm::vec3& center, float radius, int segments, int rings) {
    TriangleMesh mesh;
    // Poles are single vertices so no zero-area triangles are generated.
    mesh.positions.push_back(center + glm::vec3(0, radius, 0));
    mesh.normals.emplace_back(0, 1, 0);
    for (int r = 1; r < rings; ++r) {
        const float theta = kPi * float(r) / float(rings);
        for (int s = 0; s < segments; ++s) {
            const float phi = 2.0f * kPi * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            mesh.positions.push_back(center + radius * n);
            mesh.normals.push_back(n);
        }
    }
    mesh.positions.push_back(center - glm::vec3(0, radius, 0));
    mesh.normals.emplace_back(0, -1, 0);
    const unsigned south = unsigned(mesh.positions.size() - 1);
    auto ring = [&](int r, int s) { return unsigned(1 + (r - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(0u, ring(1, s), ring(1, s + 1));
    for (int r = 1; r + 1 < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
            mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
        }
    }
    for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(south, ring(rings - 1, s + 1), ring(rings - 1, s));
    finish(mesh, "generated sphere");
    mesh.stats.closed = true;
    return mesh;
}

TriangleMesh makeGroundPlane(float halfSize, float height, int cells) {
    TriangleMesh mesh;
    for (int j = 0; j <= cells; ++j) {
        for (int i = 0; i <= cells; ++i) {
            const float x = -halfSize + 2.0f * halfSize * float(i) / float(cells);
            const float z = -halfSize + 2.0f * halfSize * float(j) / float(cells);
            mesh.positions.emplace_back(x, height, z);
            mesh.normals.emplace_back(0, 1, 0);
        }
    }
    auto id = [&](int i, int j) { return unsigned(j * (cells + 1) + i); };
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            mesh.triangles.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j + 1));
            mesh.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i + 1, j));
        }
    }
    finish(mesh, "generated plane");
    return mesh;
}

TriangleMesh makeTorus(const glm::vec3& center, float majorRadius, float minorRadius, int majorSegments, int minorSegments) {
    TriangleMesh mesh;
    for (int i = 0; i < majorSegments; ++i) {
        const float u = 2.0f * kPi * float(i) / float(majorSegments);
        const glm::vec3 axis(std::cos(u), 0.0f, -std::sin(u));
        for (int j = 0; j < minorSegments; ++j) {
            const float v = 2.0f * kPi * float(j) / float(minorSegments);
            const glm::vec3 n = std::cos(v) * axis + std::sin(v) * glm::vec3(0, 1, 0);
            mesh.positions.push_back(center + majorRadius * axis + minorRadius * n);
            mesh.normals.push_back(n);
        }
    }
    auto id = [&](int i, int j) { return unsigned((i % majorSegments) * minorSegments + (j % minorSegments)); };
    for (int i = 0; i < majorSegments; ++i) {
        for (int j = 0; j < minorSegments; ++j) {
            mesh.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
            mesh.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
        }
    }
    finish(mesh, "generated torus");
    mesh.stats.closed = true;
    return mesh;
}

TriangleMesh makeSphereWithTriangles(std::size_t triangles, float radius) {
    // 2 * s * (r - 1) triangles with s = 2r.
    const int rings = std::max(3, int(std::lround(std::sqrt(double(triangles) / 4.0))));
    return makeSphere(glm::vec3(0.0f), radius, 2 * rings, rings);
}

void writePly(const std::string& path, const TriangleMesh& mesh, bool binary) {
    writeAtomically(path, [&](const std::string& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw fileError(path, std::string("cannot write (") + std::strerror(errno) + ")");
        // ASCII at max_digits10 so that every float reads back as the same float.
        out.precision(std::numeric_limits<float>::max_digits10);
        out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
            << "element vertex " << mesh.positions.size() << "\n"
            << "property float x\nproperty float y\nproperty float z\n"
            << "property float nx\nproperty float ny\nproperty float nz\n"
            << "element face " << mesh.triangles.size() << "\n"
            << "property list uchar int vertex_indices\nend_header\n";
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const float v[6] = {mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z,
                                mesh.normals[i].x,   mesh.normals[i].y,   mesh.normals[i].z};
            if (binary) {
                out.write(reinterpret_cast<const char*>(v), sizeof v);
            } else {
                out << v[0] << ' ' << v[1] << ' ' << v[2] << ' ' << v[3] << ' ' << v[4] << ' ' << v[5] << '\n';
            }
        }
        for (const glm::uvec3& t : mesh.triangles) {
            if (binary) {
                const unsigned char three = 3;
                const int ids[3] = {int(t.x), int(t.y), int(t.z)};
                out.write(reinterpret_cast<const char*>(&three), 1);
                out.write(reinterpret_cast<const char*>(ids), sizeof ids);
            } else {
                out << "3 " << t.x << ' ' << t.y << ' ' << t.z << '\n';
            }
        }
        out.close();
        if (!out) throw fileError(path, "write failed");
    });
}

}  // namespace celray
