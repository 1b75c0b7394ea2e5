#pragma once
// Diffuse textures in the traced image: after a packet's surface is shaded, each lane on a
// textured material of a mesh with texture coordinates gets its diffuse colour multiplied by the
// texture, filtered over the pixel's footprint. The footprint comes from ray differentials: the
// rays through the next pixel to the right and the next one up meet the hit triangle's plane at
// texture coordinates whose differences from the hit's are the derivatives OpenGL's fragment
// shader takes across its 2x2 quad, so both back ends pick the same MIP levels. Where the camera's
// rays are unprojected (RayCamera::unprojects(), every ordinary camera), the texture coordinate on
// a triangle's plane is a ratio of two linear functions of the window position, set up once per
// triangle a packet meets (TriangleMap): the three rays then cost a few multiply-adds and divides.
// The texture is a pyramid celray holds (TextureSampler). A render without a textured object has
// no TextureShading and pays one null test per packet. Private to tracer/.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene.hpp>
#include "toon/image/texture_sampler.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"

namespace celray {

// Per lane a ray (origin and direction, world space): the rays one pixel right and one pixel up
// of a bounce packet's own, carried along the same mirrors and glass (secondary_rays.hpp) so that
// a texture seen in a mirror gets the footprint it has there.
struct LaneRays {
    alignas(64) float org[3][kShadeLanes];
    alignas(64) float dir[3][kShadeLanes];
    void set(int lane, const glm::vec3& o, const glm::vec3& d) {
        for (int k = 0; k < 3; ++k) org[k][lane] = o[k], dir[k][lane] = d[k];
    }
    glm::vec3 origin(int lane) const { return glm::vec3(org[0][lane], org[1][lane], org[2][lane]); }
    glm::vec3 direction(int lane) const { return glm::vec3(dir[0][lane], dir[1][lane], dir[2][lane]); }
};

class TextureShading {
public:
    // Null when no object has both a textured material and texture coordinates. Opens every
    // texture (Error naming the file when one cannot be read).
    static std::unique_ptr<TextureShading> make(const Scene& scene, const RayCamera& camera);

    // Lanes of the 4x4 block at (bx, by), sub-pixel sample (sx, sy) of `samples` per side: the
    // textured ones get diffuse *= texture and textured[lane] = 1, the others textured[lane] = 0.
    void apply(const PacketHits& hits, int bx, int by, int sx, int sy, int samples, PacketSurface& surface,
               int* textured) const;

    // apply() for the points of a bounce packet (hits.secondary): the footprint is where the
    // packet's rays and their neighbours `right` and `up` meet each hit triangle's plane (ray
    // differentials through the path's planes: exact behind a flat mirror).
    void applyAlong(const PacketHits& hits, const LaneRays& right, const LaneRays& up, PacketSurface& surface, int* textured) const;

    // The camera rays one pixel right and one pixel up of each lane's of the 4x4 block at (bx, by),
    // sample (sx, sy): where a bounce path's neighbours start.
    void neighbourRays(int bx, int by, int sx, int sy, int samples, LaneRays& right, LaneRays& up) const;

    // The texture coordinate and footprint of a hit at barycentrics (u, v) of `primitive` on
    // `object`, seen by the ray through window position (wx, wy), from the camera's rays: the path
    // for any camera (its rays direct, see RayCamera), and the reference for the maps.
    TextureFootprint footprint(std::uint32_t object, std::uint32_t primitive, float u, float v, double wx, double wy) const;

    // A textured lane: the object's texture for this triangle, -1 for none.
    int textureOf(std::uint32_t object, std::uint32_t primitive) const;

    // The texture coordinate on one triangle's plane as a function of the window position (wx, wy):
    // (u, v) = (u_num . w, v_num . w) / (den . w) with w = (wx, wy, 1). Null `valid` where the plane
    // is seen edge on (or the mesh has no texture coordinates there).
    struct TriangleMap {
        glm::dvec3 uNum{0.0}, vNum{0.0}, den{0.0};
        glm::vec2 texcoord[3];
        bool valid = false;
    };
    TriangleMap triangleMap(std::uint32_t object, std::uint32_t primitive) const;
    // The footprint from a triangle's map: the same as footprint() to rounding.
    static TextureFootprint footprint(const TriangleMap& map, float u, float v, double wx, double wy);

    struct Object {
        const glm::vec3* positions = nullptr;
        const glm::vec2* texcoords = nullptr;  // null: the mesh has none, nothing is textured
        const glm::uvec3* triangles = nullptr;
        const std::uint32_t* slots = nullptr;  // null: every triangle uses textureOfSlot[0]
        glm::dmat4 model{1.0};
        std::vector<int> textureOfSlot;        // TextureSampler index, -1 none

        // A triangle's corners in world space and its texture coordinates, in double: what both
        // the footprint and the per-triangle map start from.
        void worldTriangle(std::uint32_t primitive, glm::dvec3 p[3], glm::dvec2 t[3]) const {
            const glm::uvec3 tri = triangles[primitive];
            for (int k = 0; k < 3; ++k) {
                p[k] = glm::dvec3(model * glm::dvec4(glm::dvec3(positions[tri[k]]), 1.0));
                t[k] = glm::dvec2(texcoords[tri[k]]);
            }
        }
    };

private:
    TextureShading(const RayCamera& camera, int width, int height);
    RayCamera camera_;
    int height_;
    glm::dmat4 windowToWorld_;  // homogeneous window position (wx, wy, ndc z, 1) -> world, as the rays unproject
    TextureSampler sampler_;
    std::vector<Object> objects_;
};

}  // namespace celray
