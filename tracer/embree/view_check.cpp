#include "tracer/embree/view_check.hpp"

#include <algorithm>
#include <cmath>

#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"

namespace celray {

ViewSamples sampleView(const Scene& scene, const TraceScene& traced, int rays) {
    const int width = scene.image.width, height = scene.image.height;
    const int columns = std::clamp(int(std::lround(std::sqrt(double(rays) * width / height))), 1, width);
    const int rows = std::clamp(int(std::lround(double(rays) / columns)), 1, height);
    const RayCamera camera(scene.camera, width, height);
    const glm::mat4 view = camera.view();
    // The shader's normal: mat3(transpose(inverse(view * model))) * the interpolated vertex normal,
    // as the tile kernel forms it, so the sign of N.V is the one the shading sees.
    std::vector<glm::mat3> normalMatrices;
    for (const SceneObject& object : scene.objects) normalMatrices.push_back(glm::mat3(glm::transpose(glm::inverse(view * object.model))));

    const RTCScene embreeScene = TraceSceneAccess::impl(traced).scene;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    ViewSamples out;
    out.objects.resize(scene.objects.size());
    for (int row = 0; row < rows; ++row) {
        for (int column = 0; column < columns; ++column) {
            const PrimaryRay ray = camera.ray((column + 0.5) * width / columns, (row + 0.5) * height / rows);
            RTCRayHit rh{};
            rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
            rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y, rh.ray.dir_z = ray.direction.z;
            rh.ray.tnear = ray.tnear;
            rh.ray.tfar = ray.tfar;  // the far plane (-inf where the camera has no ray there)
            rh.ray.mask = 0xFFFFFFFFu;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(embreeScene, &context, &rh);
            ++out.samples;
            const unsigned object = hitObject(rh.hit);
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || object >= scene.objects.size()) continue;

            const TriangleMesh& mesh = *scene.objects[object].mesh;
            const glm::uvec3 t = mesh.triangles[rh.hit.primID];
            const float u = rh.hit.u, v = rh.hit.v;
            const glm::vec3 n = (1.0f - u - v) * mesh.normals[t.x] + u * mesh.normals[t.y] + v * mesh.normals[t.z];
            const glm::vec3 normal = normalMatrices[object] * n;
            const glm::vec3 hitPoint = ray.origin + rh.ray.tfar * ray.direction;
            const glm::vec3 position = glm::vec3(view * glm::vec4(hitPoint, 1.0f));
            const float facing = glm::dot(glm::normalize(normal), glm::normalize(-position));

            for (ViewCounts* counts : {&out.total, &out.objects[object]}) {
                ++counts->covered;
                counts->backFacing += facing < 0.0f;
                counts->silhouette += !(std::max(0.0f, facing) > silhouetteCutoff(scene.toon));
            }
        }
    }
    return out;
}

}  // namespace celray
