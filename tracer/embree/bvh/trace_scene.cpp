#include <celray/trace.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "tracer/embree/bvh/build_quality_names.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/bvh/geometry_plan.hpp"
#include "tracer/embree/bvh/world_geometry.hpp"
#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "toon/base/timing.hpp"

namespace celray {

namespace {
void onEmbreeError(void* user, RTCError code, const char* message) {
    auto* sink = static_cast<EmbreeErrorSink*>(user);
    std::lock_guard<std::mutex> lock(sink->mutex);
    if (sink->message.empty()) sink->message = std::string(embreeErrorName(code)) + ": " + (message ? message : "");
}

bool onEmbreeMemory(void* user, ssize_t bytes, bool) {
    auto* memory = static_cast<EmbreeMemory*>(user);
    const long long now = memory->current.fetch_add(bytes) + bytes;
    long long peak = memory->peak.load();
    while (now > peak && !memory->peak.compare_exchange_weak(peak, now)) {
    }
    return true;  // never refuse: the monitor only measures
}

// Embree asks during a build or an update's commit whether to go on; a cancelled one fails with
// RTC_ERROR_CANCELLED. The flag is the running call's (Impl::cancel), never one that has gone.
bool continueBuild(void* impl, double) {
    const std::atomic<bool>* cancel = static_cast<const TraceScene::Impl*>(impl)->cancel;
    return !cancel || !cancel->load(std::memory_order_relaxed);
}

struct GeometryReference {
    RTCGeometry geometry;
    ~GeometryReference() {
        if (geometry) rtcReleaseGeometry(geometry);
    }
};

RTCBuildQuality toEmbree(BuildQuality q) {
    switch (q) {
        case BuildQuality::Low: return RTC_BUILD_QUALITY_LOW;
        case BuildQuality::High: return RTC_BUILD_QUALITY_HIGH;
        default: return RTC_BUILD_QUALITY_MEDIUM;
    }
}
}  // namespace

const char* embreeErrorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
        case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
        case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
        case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
        case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
        case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
        case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "RTC_ERROR_?";
}

const char* buildQualityName(BuildQuality quality) {
    switch (quality) {
        case BuildQuality::Low: return "low";
        case BuildQuality::Medium: return "medium";
        case BuildQuality::High: return "high";
    }
    return "?";
}

bool parseBuildQuality(const std::string& name, BuildQuality& out) {
    if (name == "low") { out = BuildQuality::Low; return true; }
    if (name == "medium") { out = BuildQuality::Medium; return true; }
    if (name == "high") { out = BuildQuality::High; return true; }
    return false;
}

void TraceScene::Impl::check(const char* call) {
    std::string message;
    {
        std::lock_guard<std::mutex> lock(errors.mutex);
        message.swap(errors.message);
    }
    if (!message.empty()) throw Error(std::string("embree: ") + call + ": " + message);
}

namespace {
RTCScene newScene(TraceScene::Impl& s, const BuildOptions& options) {
    RTCScene scene = rtcNewScene(s.device);
    s.check("rtcNewScene");
    int flags = RTC_SCENE_FLAG_NONE;
    if (options.compact) flags |= RTC_SCENE_FLAG_COMPACT;
    if (options.robust) flags |= RTC_SCENE_FLAG_ROBUST;
    rtcSetSceneFlags(scene, RTCSceneFlags(flags));
    rtcSetSceneBuildQuality(scene, toEmbree(options.quality));
    rtcSetSceneProgressMonitorFunction(scene, continueBuild, &s);
    return scene;
}

// A triangle geometry over `mesh`, its vertices taken through `model` into Embree's own buffer (it
// pads it as Embree requires); the index array is shared with the mesh, never copied. Returns the
// largest absolute coordinate of the copied vertices.
float attachTriangles(TraceScene::Impl& s, RTCScene scene, const TriangleMesh& mesh, const glm::mat4& model, unsigned id,
                      const BuildOptions& options) {
    // Released by the guard if any check below throws; after attaching, the scene holds it.
    const GeometryReference guard{rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE)};
    RTCGeometry geometry = guard.geometry;
    s.check("rtcNewGeometry");
    auto* vertices = static_cast<glm::vec3*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(glm::vec3), mesh.vertexCount()));
    s.check("rtcSetNewGeometryBuffer");
    const float scale = copyWorldVertices(mesh, model, vertices);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.triangles.data(), 0,
                               sizeof(glm::uvec3), mesh.triangleCount());
    s.check("rtcSetSharedGeometryBuffer");
    rtcSetGeometryBuildQuality(geometry, toEmbree(options.quality));
    rtcCommitGeometry(geometry);
    s.check("rtcCommitGeometry");
    rtcAttachGeometryByID(scene, geometry, id);
    s.check("rtcAttachGeometryByID");
    return scale;
}

void attachInstance(TraceScene::Impl& s, RTCScene meshScene, const glm::mat4& model, unsigned id) {
    const GeometryReference guard{rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_INSTANCE)};
    RTCGeometry geometry = guard.geometry;
    s.check("rtcNewGeometry");
    rtcSetGeometryInstancedScene(geometry, meshScene);
    // glm stores columns first; Embree reads the upper three rows (the model is affine).
    rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &model[0][0]);
    rtcCommitGeometry(geometry);
    s.check("rtcCommitGeometry");
    rtcAttachGeometryByID(s.scene, geometry, id);
    s.check("rtcAttachGeometryByID");
}

}  // namespace

std::size_t traceMemoryEstimate(const Scene& scene, const BuildOptions& options) {
    return estimateBytes(scene, planGeometry(scene, options.instancing));
}

TraceScene::TraceScene(const Scene& scene, const BuildOptions& options) : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    const auto start = std::chrono::steady_clock::now();
    validateGeometry(scene);  // Embree is given only coordinates it can trace, whoever built the scene
    const GeometryPlan plan = planGeometry(scene, options.instancing);
    s.estimatedBytes = estimateBytes(scene, plan);
    s.geometryBytes = geometryBytes(scene, plan);
    s.bvhTriangles = plan.bakedTriangles + plan.sharedTriangles;
    s.memoryLimit = resolveMemoryLimit(options.memoryLimit);  // each render's planes are checked against it too
    checkMemory(scene, plan, s.estimatedBytes, s.memoryLimit);

    s.options = options;
    s.options.cancel = nullptr;  // the caller's flag may not outlive this call
    s.cancel = options.cancel;
    s.sharedSlot = plan.sharedSlot;
    const std::string config = "verbose=0";
    s.device = rtcNewDevice(config.c_str());
    if (!s.device) throw Error(std::string("embree: rtcNewDevice: ") + embreeErrorName(rtcGetDeviceError(nullptr)));
    rtcSetDeviceErrorFunction(s.device, onEmbreeError, &s.errors);
    rtcSetDeviceMemoryMonitorFunction(s.device, onEmbreeMemory, &s.memory);
    s.scene = newScene(s, options);

    // One BVH per shared mesh, in object space, built before the instances that refer to it.
    std::vector<std::pair<glm::vec3, glm::vec3>> bounds;
    for (const TriangleMesh* mesh : plan.shared) {
        s.meshScenes.push_back(newScene(s, options));
        attachTriangles(s, s.meshScenes.back(), *mesh, glm::mat4(1.0f), 0, options);
        rtcCommitScene(s.meshScenes.back());
        s.check("rtcCommitScene");
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& p : mesh->positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        bounds.emplace_back(lo, hi);
    }
    s.sharedBounds = bounds;

    s.instances.any = plan.instances > 0;
    if (s.instances.any) s.instances.normalToWorld.assign(scene.objects.size(), glm::mat3(1.0f));
    float scale = 0.0f;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const int slot = plan.sharedSlot[i];
        float objectScale = 0.0f;
        if (slot < 0) {
            objectScale = attachTriangles(s, s.scene, *object.mesh, object.model, unsigned(i), options);
        } else {
            attachInstance(s, s.meshScenes[std::size_t(slot)], object.model, unsigned(i));
            s.instances.normalToWorld[i] = cofactor(glm::mat3(object.model));
            objectScale = instanceScale(bounds[std::size_t(slot)].first, bounds[std::size_t(slot)].second, object.model);
        }
        scale = std::fmax(scale, objectScale);
        s.objectScales.push_back(objectScale);
        s.triangles += object.mesh->triangleCount();
        s.models.push_back(object.model);
        s.meshes.push_back(object.mesh.get());
    }
    s.instanceCount = plan.instances;
    rtcCommitScene(s.scene);
    s.check("rtcCommitScene");
    s.cancel = nullptr;
    s.scale = scale > 0.0f ? scale : 1.0f;
    s.fingerprints = fingerprintMeshes(s.meshes);
    s.buildSeconds = secondsSince(start);
}

// The handles are released by Impl, so a constructor that throws half-way releases what it made.
TraceScene::Impl::~Impl() {
    if (scene) rtcReleaseScene(scene);
    for (RTCScene meshScene : meshScenes) rtcReleaseScene(meshScene);
    if (device) rtcReleaseDevice(device);
}

TraceScene::~TraceScene() = default;

double TraceScene::buildSeconds() const { return impl_->buildSeconds; }
std::size_t TraceScene::embreeBytes() const { return std::size_t(std::max(0LL, impl_->memory.current.load())); }
std::size_t TraceScene::embreePeakBytes() const { return std::size_t(std::max(0LL, impl_->memory.peak.load())); }
std::size_t TraceScene::triangleCount() const { return impl_->triangles; }
std::size_t TraceScene::instanceCount() const { return impl_->instanceCount; }
std::size_t TraceScene::estimatedBytes() const { return impl_->estimatedBytes; }
float TraceScene::sceneScale() const { return impl_->scale; }

}  // namespace celray
