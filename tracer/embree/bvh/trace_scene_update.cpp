// TraceScene::update: a kept BVH brought to moved objects (refit) or rebuilt when the geometry changed.
#include <celray/trace.hpp>

#include <cmath>
#include <mutex>
#include <string>
#include <utility>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/bvh/world_geometry.hpp"

namespace celray {

namespace {

// The same objects with the same meshes as traced, the meshes' numbers unchanged: only models may differ.
bool sameGeometry(const Scene& scene, const TraceScene::Impl& s) {
    if (s.interrupted || scene.objects.size() != s.meshes.size()) return false;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].mesh.get() != s.meshes[i]) return false;
    for (const auto& [mesh, fingerprint] : s.fingerprints)
        if (meshFingerprint(*mesh) != fingerprint) return false;
    return true;
}

// Object i's new model, as the build would have set it: an instance's transform and normal matrix,
// or a baked object's world-space vertices copied again into the buffer Embree already has.
float moveObject(TraceScene::Impl& s, std::size_t i, const SceneObject& object) {
    RTCGeometry geometry = rtcGetGeometry(s.scene, unsigned(i));
    s.check("rtcGetGeometry");
    const int slot = s.sharedSlot[i];
    float scale = 0.0f;
    if (slot < 0) {
        auto* vertices = static_cast<glm::vec3*>(rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_VERTEX, 0));
        s.check("rtcGetGeometryBufferData");
        scale = copyWorldVertices(*object.mesh, object.model, vertices);
        rtcUpdateGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0);
        s.check("rtcUpdateGeometryBuffer");
    } else {
        rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &object.model[0][0]);
        s.instances.normalToWorld[i] = cofactor(glm::mat3(object.model));
        const auto& [lo, hi] = s.sharedBounds[std::size_t(slot)];
        scale = instanceScale(lo, hi, object.model);
    }
    rtcCommitGeometry(geometry);
    s.check("rtcCommitGeometry");
    return scale;
}

}  // namespace

void checkTracedScene(const Scene& scene, const TraceScene::Impl& traced) {
    if (traced.interrupted)
        throw fileError(scene.source, "the TraceScene's last update was interrupted: update it again before rendering");
    if (scene.objects.size() != traced.meshes.size())
        throw fileError(scene.source, "the scene has " + std::to_string(scene.objects.size()) + " objects and its TraceScene traces " +
                                          std::to_string(traced.meshes.size()) + ": update the TraceScene (TraceScene::update) first");
}

bool TraceScene::matches(const Scene& scene) const {
    const Impl& s = *impl_;
    if (s.interrupted || scene.objects.size() != s.meshes.size()) return false;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].mesh.get() != s.meshes[i] || scene.objects[i].model != s.models[i]) return false;
    return true;
}

TraceUpdate TraceScene::update(const Scene& scene, const std::atomic<bool>* cancel) {
    validateGeometry(scene);
    if (!sameGeometry(scene, *impl_)) {
        BuildOptions options = impl_->options;
        options.cancel = cancel;
        TraceScene fresh(scene, options);  // throws before anything here changed
        std::swap(impl_, fresh.impl_);
        return TraceUpdate::Rebuilt;
    }
    Impl& s = *impl_;
    bool moved = false;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (scene.objects[i].model == s.models[i]) continue;
        // From here until the commit succeeds the geometry is half-way: a failure leaves it to be rebuilt.
        s.interrupted = true;
        s.objectScales[i] = moveObject(s, i, scene.objects[i]);
        s.models[i] = scene.objects[i].model;
        moved = true;
    }
    if (!moved) return TraceUpdate::Kept;
    s.interrupted = true;
    s.cancel = cancel;
    rtcCommitScene(s.scene);
    s.cancel = nullptr;
    std::string failed;
    {
        std::lock_guard<std::mutex> lock(s.errors.mutex);
        failed.swap(s.errors.message);
    }
    if (!failed.empty()) {
        if (cancel && cancel->load()) throw Error("render interrupted");
        throw Error("embree: rtcCommitScene: " + failed);
    }
    float scale = 0.0f;
    for (const float objectScale : s.objectScales) scale = std::fmax(scale, objectScale);
    s.scale = scale > 0.0f ? scale : 1.0f;
    s.interrupted = false;
    return TraceUpdate::Refit;
}

}  // namespace celray
