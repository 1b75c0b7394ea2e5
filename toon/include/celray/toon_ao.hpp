#pragma once
// Stepped ambient occlusion, a toon option of the general model (the scene file's toon.ao): each
// visible point casts `samples` rays over the hemisphere around its shading normal; a ray blocked
// within `distance` counts 1, one that is not 0 (each sample thresholded, never weighted by its
// hit distance), and the blocked share is cut into `steps` flat steps `threshold` apart, so the
// occlusion reads as bands rather than as noise. Only the ray tracer traces it; the raster back
// end has no rays and ignores it (compare explains those pixels). Formulas: scenes/README.md.
#include <array>
#include <string>

#include <glm/glm.hpp>

#include <celray/parameter_table.hpp>

namespace celray {

struct ToonAmbientOcclusion {
    bool enabled = false;
    float distance = 1.0f;   // world units: a ray blocked nearer than this occludes
    int samples = 8;         // rays per shading point (per pixel sample)
    int steps = 2;           // darkening levels above none
    float threshold = 0.25f; // the blocked share per step: step k from a share of k * threshold
    float strength = 0.5f;   // the darkening at the last step: colour * (1 - strength * k / steps)
};

inline constexpr int kMaxAoSamples = 256;
inline constexpr int kMaxAoSteps = 16;

inline constexpr std::array<Field<ToonAmbientOcclusion>, 6> kAmbientOcclusionFields = {
    fields::flag("enabled", &ToonAmbientOcclusion::enabled, "false: no occlusion (a block given turns it on)"),
    fields::number("distance", &ToonAmbientOcclusion::distance, above(0), "a ray blocked nearer than this occludes", "world units"),
    fields::integer("samples", &ToonAmbientOcclusion::samples, between(1, kMaxAoSamples), "rays per shading point, a fixed stratified hemisphere"),
    fields::integer("steps", &ToonAmbientOcclusion::steps, between(1, kMaxAoSteps), "darkening levels above none"),
    fields::number("threshold", &ToonAmbientOcclusion::threshold, FieldRange{0, 1, true, false}, "the blocked share of the rays per step"),
    fields::number("strength", &ToonAmbientOcclusion::strength, between(0, 1), "the darkening at the last step: colour x (1 - strength x step / steps)"),
};

// The colour multiplier of each step k = 0..steps (1 at k = 0): the only values occlusion gives.
float occlusionKeep(const ToonAmbientOcclusion& ao, int step);

// A colour darkened by the step its blocked share (0 to 1) falls in; exactly `color` at step 0.
glm::vec3 occludedColor(const ToonAmbientOcclusion& ao, const glm::vec3& color, float blockedShare);

// Throws Error("<source>: <path>.<key>: what is wrong") for a key out of its range.
void validateAmbientOcclusion(const ToonAmbientOcclusion& ao, const std::string& source, const std::string& path);

}  // namespace celray
