#pragma once
// Private to tracer/: traces and shades tiles. Split from the scheduler so the bench can time the
// same kernel the renderer runs.
//
// A tile is 8x8 pixels, four 4x4 packets. Per packet and sub-pixel sample: the rays come from the
// precomputed grid, one rtcIntersect16 with the coherent flag, the seed's shading for all 16 lanes
// at once (packet_shading.hpp), one rtcOccluded16 for the lanes a blocked light would change, and
// the colours go to a tile-local accumulator that is written out once. Nothing is allocated per
// tile or per pixel.
#include <embree3/rtcore.h>

#include <memory>
#include <vector>

#include <celray/material.hpp>
#include <celray/toon_preset.hpp>
#include "tracer/embree/passes/aov_samples.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/kernel/fill_lighting.hpp"
#include "toon/image/framebuffer.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"
#include "tracer/embree/kernel/pixel_filter.hpp"
#include "tracer/embree/kernel/primary_rays.hpp"
#include "tracer/embree/kernel/ambient_occlusion.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"
#include "tracer/embree/kernel/secondary_rays.hpp"
#include "tracer/embree/kernel/texture_shading.hpp"

namespace celray {

constexpr int kTileSize = 8;

struct ShadingContext {
    RTCScene scene;
    PrimaryRayGrid grid;
    ShadingConstants constants;
    std::vector<ShadingObject> objects;
    // The toon models objects and materials have of their own (Scene::toonModelOf), resolved
    // per object and slot: looks[k] is `constants` with look k's model, objectLooks[object][slot]
    // the look of that slot (one entry for an object without slots). Empty when no object or
    // material has its own model: every lane then shades with `constants`, as always.
    std::vector<ShadingConstants> looks;
    std::vector<std::vector<std::uint32_t>> objectLooks;
    ShadowSetup shadowSetup;
    FillLighting fills;  // the lights beyond the key; none in a one-light scene
    OcclusionSetup occlusion;  // toon.ao; not enabled for most scenes
    SecondarySetup secondary;  // mirrors and glass; not enabled for most scenes
    glm::vec3 background;
    bool shadows;
    int width, height, samples;
    bool clampSamples;
    bool keepRecords;
    bool keepIds;  // fill Framebuffer::lineHits (the feature-line pass)
    // projection * view in double, for PixelRecord::depth only (read where records are kept):
    // the tracer's side of that comparison adds next to no rounding of its own.
    glm::dmat4 depthProjection;
    const InstanceTable* instances = nullptr;  // for resolvePacketHits
    // Null unless an object has a textured material and texture coordinates.
    std::shared_ptr<const TextureShading> textures;
    // Null unless the reconstruction filter is wider than a pixel's box: every sample is also
    // stored there for resolveFilter (pixel_filter.hpp).
    SampleBuffer* sampleBuffer = nullptr;
    AovSamples* aovs = nullptr;  // set when the render writes passes (aov_samples.hpp)
    // Some material has opacity < 1: semi-transparent hits are composited with what lies behind
    // (transparency.hpp). False keeps the plain kernel, bit for bit.
    bool transparent = false;
};

ShadingContext makeShadingContext(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera,
                                  bool shadows, bool clampSamples, bool keepRecords);

struct TileCounters {
    std::size_t primaryRays = 0;
    std::size_t shadowRays = 0;
    std::size_t occlusionRays = 0;
    std::size_t secondaryRays = 0;  // mirror and glass bounces
};

// The key light's shadow rays for the hit lanes of a shaded packet; shadowed[lane] = 1 where the
// light is blocked. Primary and bounce packets alike.
void traceShadowRays(const ShadingContext& c, const PacketSurface& s, const int* hit, const RTCHit16& h, int* shadowed,
                     TileCounters& counters);

// Where the tile grid starts (-3 to 0): blocks of four pixels then begin on 64-byte boundaries of
// the framebuffer's rows, so a block row is one whole cache line, streamed to memory.
int tileOrigin(const Framebuffer& framebuffer);

// The intersect context of a packet whose rays stay beside their neighbouring pixels' (primary
// rays, shadow rays towards one light, the layers behind a pane): Embree's coherent traversal.
RTCIntersectContext coherentContext();

// Renders the tiles given to it, in order, through a three-stage pipeline over passes (one tile,
// one sub-pixel sample). A pass is traced and the indices of its hit triangles prefetched; while
// the next pass is traced those indices are read and the vertex normals prefetched; one pass later
// still it is shaded. So the cache misses of the shading data, which the traversal never touches,
// overlap the traversal of the following passes instead of stalling the shader. Each pixel still
// depends only on its own rays: the image is the same for any tile order and thread count.
class TileRenderer {
public:
    TileRenderer(const ShadingContext& context, Framebuffer& framebuffer, TileCounters& counters);
    ~TileRenderer();
    TileRenderer(const TileRenderer&) = delete;
    TileRenderer& operator=(const TileRenderer&) = delete;

    // Queues pixels [x0, x0 + 8) x [y0, y0 + 8) (clipped to the image; x0 >= -3).
    void add(int x0, int y0);
    // Finishes every queued tile: when it returns, their pixels are in the framebuffer.
    void finish();

    struct Pass;
    struct Storage;

private:
    void trace(Pass& pass);
    void fetch(Pass& pass);
    void shade(Pass& pass);
    Pass& slot(long long index);

    const ShadingContext& c_;
    Framebuffer& fb_;
    TileCounters& counters_;
    Storage* storage_;                 // three passes in flight and the shading scratch, ~25 KiB
    std::unique_ptr<Storage> owned_;   // only when the thread's own storage is taken
    long long traced_ = 0, fetched_ = 0, shaded_ = 0;
};

}  // namespace celray
