#include "tracer/embree/kernel/texture_shading.hpp"

#include <cmath>

namespace celray {

namespace {

// Barycentrics (weights of corners 1 and 2, as Embree's u and v) where a ray meets the plane of
// the triangle; false when it runs along the plane.
bool planeBarycentrics(const glm::dvec3 p[3], const PrimaryRay& ray, glm::dvec2& out) {
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec3 n = glm::cross(e1, e2);
    const glm::dvec3 o(ray.origin), d(ray.direction);
    const double facing = glm::dot(d, n);
    if (!(std::fabs(facing) > 1e-300)) return false;
    const glm::dvec3 r = o + d * (glm::dot(p[0] - o, n) / facing) - p[0];
    const double d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
    const double d20 = glm::dot(r, e1), d21 = glm::dot(r, e2);
    const double denominator = d00 * d11 - d01 * d01;
    if (!(std::fabs(denominator) > 0.0)) return false;
    out = glm::dvec2((d11 * d20 - d01 * d21) / denominator, (d00 * d21 - d01 * d20) / denominator);
    return std::isfinite(out.x) && std::isfinite(out.y);
}

glm::dvec2 interpolate(const glm::dvec2 t[3], const glm::dvec2& b) { return t[0] + b.x * (t[1] - t[0]) + b.y * (t[2] - t[0]); }

}  // namespace

std::unique_ptr<TextureShading> TextureShading::make(const Scene& scene, const RayCamera& camera) {
    std::unique_ptr<TextureShading> out(new TextureShading(camera, scene.image.height));
    bool any = false;
    for (const SceneObject& object : scene.objects) {
        Object data;
        const TriangleMesh& mesh = *object.mesh;
        const bool slotted = object.hasMaterialSlots();
        const std::uint32_t slotCount = slotted ? mesh.slotCount() : 1;
        data.textureOfSlot.assign(slotCount, -1);
        if (!mesh.texcoords.empty() && mesh.texcoords.size() == mesh.positions.size()) {
            for (std::uint32_t s = 0; s < slotCount; ++s) {
                const TextureRef& texture = object.materialFor(s).diffuseTexture;
                if (texture.empty()) continue;
                data.textureOfSlot[s] = out->sampler_.add(texture);
                any = true;
            }
            data.positions = mesh.positions.data();
            data.texcoords = mesh.texcoords.data();
            data.triangles = mesh.triangles.data();
            data.slots = slotted ? mesh.materialSlots.data() : nullptr;
            data.model = glm::dmat4(object.model);
        }
        out->objects_.push_back(std::move(data));
    }
    if (!any) out.reset();
    return out;
}

int TextureShading::textureOf(std::uint32_t object, std::uint32_t primitive) const {
    const Object& o = objects_[object];
    if (!o.texcoords) return -1;
    return o.textureOfSlot[o.slots ? o.slots[primitive] : 0];
}

TextureFootprint TextureShading::footprint(std::uint32_t object, std::uint32_t primitive, float u, float v, double wx,
                                           double wy) const {
    const Object& o = objects_[object];
    const glm::uvec3 tri = o.triangles[primitive];
    glm::dvec3 p[3];
    glm::dvec2 t[3];
    for (int k = 0; k < 3; ++k) {
        p[k] = glm::dvec3(o.model * glm::dvec4(glm::dvec3(o.positions[tri[k]]), 1.0));
        t[k] = glm::dvec2(o.texcoords[tri[k]]);
    }
    TextureFootprint f;
    const glm::dvec2 at = interpolate(t, glm::dvec2(u, v));
    f.uv = glm::vec2(at);
    // The centre through the same plane arithmetic as its neighbours, so their differences are
    // not polluted by the two computations' different rounding.
    glm::dvec2 centre, right, up;
    if (!planeBarycentrics(p, camera_.ray(wx, wy), centre)) return f;
    const glm::dvec2 c = interpolate(t, centre);
    // A neighbour ray that misses the plane (grazing view): the footprint of the other one.
    const bool hasRight = planeBarycentrics(p, camera_.ray(wx + 1.0, wy), right);
    const bool hasUp = planeBarycentrics(p, camera_.ray(wx, wy + 1.0), up);
    if (hasRight) f.dx = glm::vec2(interpolate(t, right) - c);
    if (hasUp) f.dy = glm::vec2(interpolate(t, up) - c);
    if (!hasRight) f.dx = f.dy;
    if (!hasUp) f.dy = f.dx;
    return f;
}

void TextureShading::apply(const PacketHits& hits, int bx, int by, int sx, int sy, int samples, PacketSurface& surface,
                           int* textured) const {
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        textured[lane] = 0;
        if (!hits.hit[lane]) continue;
        const int texture = textureOf(hits.object[lane], hits.primitive[lane]);
        if (texture < 0) continue;
        // The window position PrimaryRayGrid gives this lane's ray (origin bottom-left).
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        const double wx = x + (sx + 0.5) / samples, wy = (height_ - 1 - y) + (sy + 0.5) / samples;
        const TextureFootprint f = footprint(hits.object[lane], hits.primitive[lane], hits.u[lane], hits.v[lane], wx, wy);
        const glm::vec3 colour = sampler_.sample(texture, f);
        // diffuseColor * texture, the one product the raster's fragment shader makes.
        surface.diffuseR[lane] *= colour.r;
        surface.diffuseG[lane] *= colour.g;
        surface.diffuseB[lane] *= colour.b;
        textured[lane] = 1;
    }
}

}  // namespace celray
