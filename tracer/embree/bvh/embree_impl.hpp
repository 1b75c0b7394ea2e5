#pragma once
// Private to tracer/embree: the Embree handles behind TraceScene.
#include <embree3/rtcore.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>
#include "toon/mesh/repair/joined_edges.hpp"
#include "toon/mesh/repair/triangle_adjacency.hpp"
#include "toon/scene/memory_limit.hpp"
#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/bvh/world_geometry.hpp"

namespace celray {

// Embree reports errors through a callback; it records the first one so the caller can turn it
// into an exception once the Embree call has returned.
struct EmbreeErrorSink {
    std::mutex mutex;
    std::string message;
};

struct ObjectShadingData {
    glm::mat3 normalMatrix;          // mat3(transpose(inverse(view * model))), set per render
    const glm::vec3* normals;        // object-space vertex normals
    const glm::uvec3* triangles;
};

// Embree's memory monitor callback keeps these up to date (from its build threads).
struct EmbreeMemory {
    std::atomic<long long> current{0};
    std::atomic<long long> peak{0};
};

struct TraceScene::Impl {
    Impl() = default;
    ~Impl();  // releases the scene, then the device
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    RTCDevice device = nullptr;
    RTCScene scene = nullptr;           // the top level: baked objects and instances
    std::vector<RTCScene> meshScenes;   // one per instanced mesh, in the mesh's own space
    InstanceTable instances;
    std::size_t instanceCount = 0;
    std::size_t estimatedBytes = 0;
    std::size_t geometryBytes = 0;  // of estimatedBytes, what the BVH and objects take (no frame)
    std::size_t bvhTriangles = 0;   // in the BVHs, each shared mesh once
    MemoryLimit memoryLimit{0, ""}; // resolved when built: every render is held to it
    EmbreeErrorSink errors;
    EmbreeMemory memory;
    double buildSeconds = 0.0;
    std::size_t triangles = 0;
    float scale = 1.0f;
    std::vector<glm::mat4> models;            // per object, as traced now
    std::vector<const TriangleMesh*> meshes;  // per object

    // What TraceScene::update needs to refit rather than rebuild.
    BuildOptions options;                     // as built, without the cancel flag
    const std::atomic<bool>* cancel = nullptr;  // the running build's or update's, read by Embree's progress callback
    std::vector<int> sharedSlot;              // per object: its shared mesh, or -1 when baked (GeometryPlan)
    std::vector<float> objectScales;          // per object: its largest absolute world coordinate
    std::vector<std::pair<glm::vec3, glm::vec3>> sharedBounds;  // per shared mesh: its bounding box
    std::vector<std::pair<const TriangleMesh*, MeshFingerprint>> fingerprints;  // each distinct mesh once
    bool interrupted = false;  // an update's commit was cancelled: the BVH is unusable until the next update

    // Throws Error("embree: <call>: <code>: <message>") if Embree reported an error.
    void check(const char* call);

    // The welded adjacency of one of `meshes`, built the first time a render asks for it (only a
    // style that draws contour or crease lines does) and kept for every later render of the scene.
    // Safe to call from several renders at once.
    const TriangleAdjacency& adjacency(const TriangleMesh& mesh) const;
    // The joined edges of one of `meshes`, in clusters (the contour pass's candidates), made from
    // its adjacency the first time a style draws contour and kept likewise.
    const JoinedEdges& joinedEdges(const TriangleMesh& mesh) const;

private:
    struct MeshTopology {
        const TriangleMesh* mesh;
        std::unique_ptr<const TriangleAdjacency> adjacency;
        std::unique_ptr<const JoinedEdges> joined;  // null until asked for
    };
    struct TopologyCache {
        std::mutex mutex;
        std::vector<MeshTopology> built;
    };
    MeshTopology& topologyLocked(const TriangleMesh& mesh) const;
    mutable TopologyCache topologies_;
};
// Throws Error when `scene` cannot be rendered with this TraceScene: another number of objects than
// it traces, or an update that was interrupted (called by every render before it traces).
void checkTracedScene(const Scene& scene, const TraceScene::Impl& traced);


// The tracer's own way in to a TraceScene's Embree handles (the public class keeps them opaque).
struct TraceSceneAccess {
    static const TraceScene::Impl& impl(const TraceScene& traced) { return *traced.impl_; }
};

const char* embreeErrorName(RTCError code);

}  // namespace celray
