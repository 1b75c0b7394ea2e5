#include "toon/raster/probe_values.hpp"

namespace celray::raster {

RasterProbe probeFromTarget(const std::vector<glm::vec4>& values, const std::vector<glm::uvec2>& ids, int width, int height,
                            const std::function<const std::vector<std::uint32_t>*(std::uint32_t object)>& meshTriangle) {
    RasterProbe probe;
    probe.width = width;
    probe.height = height;
    const std::size_t n = values.size();
    probe.intensity.resize(n);
    probe.facing.resize(n);
    probe.depth.resize(n);
    probe.object.resize(n);
    probe.primitive.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool hit = ids[i].x != 0;
        probe.intensity[i] = values[i].x;
        probe.facing[i] = values[i].y;
        probe.depth[i] = hit ? values[i].z : 1.0f;  // the float target clears to 0, the depth buffer to 1
        probe.object[i] = hit ? ids[i].x - 1 : kNoHit;
        probe.primitive[i] = hit ? ids[i].y - 1 : kNoHit;
        if (!hit) continue;
        const std::vector<std::uint32_t>* table = meshTriangle(probe.object[i]);
        if (table && probe.primitive[i] < table->size()) probe.primitive[i] = (*table)[probe.primitive[i]];
    }
    return probe;
}

}  // namespace celray::raster
