#pragma once
// Private to tracer/embree: toon models of objects and materials of their own (Scene::toonModelOf)
// in the lanes. Each distinct model is a "look", resolved once per render into a small table per
// object and slot (ShadingContext::looks, objectLooks); a packet's lanes pick their look there,
// with no lookup by key, and a scene without overrides never comes here.
#include <cstdint>

#include <celray/scene.hpp>
#include "tracer/embree/kernel/packet_shading.hpp"
#include "tracer/embree/kernel/tile_kernel.hpp"

namespace celray {

// Fills c.looks and c.objectLooks from the scene (after c.constants and c.objects); leaves them
// empty when no object or material has a model of its own.
void addToonLooks(const Scene& scene, ShadingContext& c);

// toonColor with each lane's look; look[lane] receives it (0 in lanes without a hit). Each look
// present shades the whole packet and its lanes keep that look's values: lanes are independent,
// so every lane is bit for bit what a packet of its look alone gives.
void toonColorByLook(const ShadingContext& c, const PacketHits& hits, const PacketSurface& s, const int* shadowed, std::uint32_t* look,
                     PacketColor& scratch, PacketColor& out);

// The toon preset lane `lane` was shaded with.
inline const ToonPreset& laneToon(const ShadingContext& c, const std::uint32_t* looks, int lane) {
    return c.looks.empty() ? c.constants.toon : c.looks[looks[lane]].toon;
}

}  // namespace celray
