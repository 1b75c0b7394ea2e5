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

TextureShading::TextureShading(const RayCamera& camera, int width, int height) : camera_(camera), height_(height) {
    // Window position (wx, wy) -> NDC, then NDC -> world as RayCamera::unprojected() does.
    glm::dmat4 windowToNdc(1.0);
    windowToNdc[0][0] = 2.0 / double(width);
    windowToNdc[1][1] = 2.0 / double(height);
    windowToNdc[3] = glm::dvec4(-1.0, -1.0, 0.0, 1.0);
    windowToWorld_ = glm::inverse(glm::dmat4(camera.projection()) * glm::dmat4(camera.view())) * windowToNdc;
}

std::unique_ptr<TextureShading> TextureShading::make(const Scene& scene, const RayCamera& camera) {
    std::unique_ptr<TextureShading> out(new TextureShading(camera, scene.image.width, scene.image.height));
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
    glm::dvec3 p[3];
    glm::dvec2 t[3];
    o.worldTriangle(primitive, p, t);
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

TextureShading::TriangleMap TextureShading::triangleMap(std::uint32_t object, std::uint32_t primitive) const {
    TriangleMap map;
    const Object& o = objects_[object];
    if (!o.texcoords) return map;
    glm::dvec3 p[3];
    glm::dvec2 t[3];
    o.worldTriangle(primitive, p, t);
    const glm::uvec3 tri = o.triangles[primitive];
    for (int k = 0; k < 3; ++k) map.texcoord[k] = o.texcoords[tri[k]];
    // The barycentrics of a point P of the plane are g1.(P - p0) and g2.(P - p0) (planeBarycentrics'
    // arithmetic), so the texture coordinate is affine in P: (au, av) . (P, 1).
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const double d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
    const double denominator = d00 * d11 - d01 * d01;
    if (!(std::fabs(denominator) > 0.0)) return map;
    const glm::dvec3 g1 = (d11 * e1 - d01 * e2) / denominator, g2 = (d00 * e2 - d01 * e1) / denominator;
    const glm::dvec2 t1 = t[1] - t[0], t2 = t[2] - t[0];
    const glm::dvec3 gu = t1.x * g1 + t2.x * g2, gv = t1.y * g1 + t2.y * g2;
    const glm::dvec4 au(gu, t[0].x - glm::dot(gu, p[0])), av(gv, t[0].y - glm::dot(gv, p[0]));
    // The plane L . (P, 1) = 0 met by the ray through (wx, wy): with W = windowToWorld_ and
    // q = L W, the point is W (wx, wy, z, 1) where q . (wx, wy, z, 1) = 0; times q.z (homogeneous,
    // so the scale is free) that is wx hx + wy hy + h1 below. q.z = 0: the plane is seen edge on.
    const glm::dvec3 n = glm::cross(e1, e2);
    const glm::dvec4 plane(n, -glm::dot(n, p[0]));
    const glm::dmat4& w = windowToWorld_;
    const glm::dvec4 q(glm::dot(plane, w[0]), glm::dot(plane, w[1]), glm::dot(plane, w[2]), glm::dot(plane, w[3]));
    if (!(std::fabs(q.z) > 0.0)) return map;
    const glm::dvec4 hx = q.z * w[0] - q.x * w[2], hy = q.z * w[1] - q.y * w[2], h1 = q.z * w[3] - q.w * w[2];
    map.uNum = glm::dvec3(glm::dot(au, hx), glm::dot(au, hy), glm::dot(au, h1));
    map.vNum = glm::dvec3(glm::dot(av, hx), glm::dot(av, hy), glm::dot(av, h1));
    map.den = glm::dvec3(hx.w, hy.w, h1.w);
    map.valid = std::isfinite(glm::dot(map.uNum + map.vNum + map.den, glm::dvec3(1.0)));
    return map;
}

TextureFootprint TextureShading::footprint(const TriangleMap& map, float u, float v, double wx, double wy) {
    TextureFootprint f;
    glm::dvec2 t[3];
    for (int k = 0; k < 3; ++k) t[k] = glm::dvec2(map.texcoord[k]);
    f.uv = glm::vec2(interpolate(t, glm::dvec2(u, v)));
    if (!map.valid) return f;
    // Linear in wx and wy: the neighbours one pixel right and up add a column each.
    const glm::dvec3 at(wx, wy, 1.0);
    const double nu = glm::dot(map.uNum, at), nv = glm::dot(map.vNum, at), d = glm::dot(map.den, at);
    const glm::dvec2 c(nu / d, nv / d);
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) return f;
    const glm::dvec2 right = glm::dvec2(nu + map.uNum.x, nv + map.vNum.x) / (d + map.den.x);
    const glm::dvec2 up = glm::dvec2(nu + map.uNum.y, nv + map.vNum.y) / (d + map.den.y);
    // A neighbour that misses the plane (grazing view): the footprint of the other one.
    const bool hasRight = std::isfinite(right.x) && std::isfinite(right.y), hasUp = std::isfinite(up.x) && std::isfinite(up.y);
    if (hasRight) f.dx = glm::vec2(right - c);
    if (hasUp) f.dy = glm::vec2(up - c);
    if (!hasRight) f.dx = f.dy;
    if (!hasUp) f.dy = f.dx;
    return f;
}

void TextureShading::neighbourRays(int bx, int by, int sx, int sy, int samples, LaneRays& right, LaneRays& up) const {
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        const double wx = x + (sx + 0.5) / samples, wy = (height_ - 1 - y) + (sy + 0.5) / samples;
        const PrimaryRay r = camera_.ray(wx + 1.0, wy), u = camera_.ray(wx, wy + 1.0);
        right.set(lane, r.origin, r.direction);
        up.set(lane, u.origin, u.direction);
    }
}

void TextureShading::applyAlong(const PacketHits& hits, const LaneRays& right, const LaneRays& up, PacketSurface& surface,
                                int* textured) const {
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        textured[lane] = 0;
        if (!hits.hit[lane]) continue;
        const std::uint32_t object = hits.object[lane], primitive = hits.primitive[lane];
        const int texture = textureOf(object, primitive);
        if (texture < 0) continue;
        glm::dvec3 p[3];
        glm::dvec2 t[3];
        objects_[object].worldTriangle(primitive, p, t);
        TextureFootprint f;
        f.uv = glm::vec2(interpolate(t, glm::dvec2(hits.u[lane], hits.v[lane])));
        PrimaryRay ray;
        ray.origin = glm::vec3(hits.orgX[lane], hits.orgY[lane], hits.orgZ[lane]);
        ray.direction = glm::vec3(hits.dirX[lane], hits.dirY[lane], hits.dirZ[lane]);
        const PrimaryRay toRight{right.origin(lane), right.direction(lane)}, toUp{up.origin(lane), up.direction(lane)};
        glm::dvec2 centre, r, u;
        if (planeBarycentrics(p, ray, centre)) {
            // As footprint(): the centre through the same arithmetic as its neighbours.
            const glm::dvec2 c = interpolate(t, centre);
            const bool hasRight = planeBarycentrics(p, toRight, r), hasUp = planeBarycentrics(p, toUp, u);
            if (hasRight) f.dx = glm::vec2(interpolate(t, r) - c);
            if (hasUp) f.dy = glm::vec2(interpolate(t, u) - c);
            if (!hasRight) f.dx = f.dy;
            if (!hasUp) f.dy = f.dx;
        }
        const glm::vec3 colour = sampler_.sample(texture, f);
        surface.diffuseR[lane] *= colour.r;
        surface.diffuseG[lane] *= colour.g;
        surface.diffuseB[lane] *= colour.b;
        textured[lane] = 1;
    }
}

void TextureShading::apply(const PacketHits& hits, int bx, int by, int sx, int sy, int samples, PacketSurface& surface,
                           int* textured) const {
    // Neighbouring lanes mostly meet the same triangle: its map is made once for them.
    TriangleMap map;
    std::uint32_t mapObject = ~0u, mapPrimitive = ~0u;
    const bool unprojects = camera_.unprojects();
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        textured[lane] = 0;
        if (!hits.hit[lane]) continue;
        const std::uint32_t object = hits.object[lane], primitive = hits.primitive[lane];
        const int texture = textureOf(object, primitive);
        if (texture < 0) continue;
        // The window position PrimaryRayGrid gives this lane's ray (origin bottom-left).
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        const double wx = x + (sx + 0.5) / samples, wy = (height_ - 1 - y) + (sy + 0.5) / samples;
        TextureFootprint f;
        if (unprojects) {
            if (object != mapObject || primitive != mapPrimitive) {
                map = triangleMap(object, primitive);
                mapObject = object;
                mapPrimitive = primitive;
            }
            f = footprint(map, hits.u[lane], hits.v[lane], wx, wy);
        } else {
            f = footprint(object, primitive, hits.u[lane], hits.v[lane], wx, wy);
        }
        const glm::vec3 colour = sampler_.sample(texture, f);
        // diffuseColor * texture, the one product the raster's fragment shader makes.
        surface.diffuseR[lane] *= colour.r;
        surface.diffuseG[lane] *= colour.g;
        surface.diffuseB[lane] *= colour.b;
        textured[lane] = 1;
    }
}

}  // namespace celray
