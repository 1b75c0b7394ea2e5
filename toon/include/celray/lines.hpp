#pragma once
// Feature lines: outlines, creases, depth and material boundaries drawn at a chosen width in
// pixels of the output image, whatever the distance, resolution or curvature. The scene's "lines"
// block sets the defaults; an object's own block overrides any of them (scene_file.hpp). The
// tracer finds the lines from rays (tracer/embree/lines/feature_lines.hpp); the raster back end has none.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include <celray/parameter_table.hpp>

namespace celray {

// Bit flags: a style draws the kinds whose bits are set in LineStyle::kinds.
enum LineKind : std::uint8_t {
    kLineNone = 0,
    kLineOutline = 1,   // an object against the background or against another object
    kLineCrease = 2,    // the faces on either side meet at more than creaseAngle degrees
    kLineDepth = 4,     // the same object in front of itself (a relative depth jump)
    kLineMaterial = 8,  // two materials of the same object meet
    kLineAllKinds = 15,
};

// The scene-file names of the kinds, in bit order ("outline", "crease", "depth", "material").
const char* lineKindName(LineKind kind);

struct LineStyle {
    bool enabled = false;               // "lines": false, or no block at all, draws nothing
    float width = 2.0f;                 // full width in pixels of the output image
    glm::vec3 color{0.0f};
    std::uint8_t kinds = kLineAllKinds;
    float creaseAngle = 30.0f;          // degrees between face normals
    float depthThreshold = 0.05f;       // relative to the distance from the eye
    int quality = 1;                    // 1-4: the edge search runs on a grid of pixel/quality spacing
    int priority = 0;                   // on an edge two styles share, the higher priority draws it
    // A crease where the faces turn also on edges the shading is smooth across (today's creases by
    // face angle alone); false: only where the shading normal breaks (a hard edge, split normals).
    bool creaseOnSmooth = false;
    float minLength = 3.0f;             // strokes shorter than this, in pixels along the stroke, are dropped
};

// The keys of a "lines" block (parameter_table.hpp); priority only in an object's own block.
inline constexpr std::array<Field<LineStyle>, 10> kLineFields = {
    fields::flag("enabled", &LineStyle::enabled, "false draws no lines (a block given turns them on)"),
    fields::number("width", &LineStyle::width, between(0.25, 64), "full width in pixels of the output image", "pixels"),
    fields::color("color", &LineStyle::color, between(0, 1), "the line's colour; it covers the shading by its coverage"),
    fields::custom<LineStyle>("kinds", FieldType::List, "which lines: any of outline, crease, depth, material"),
    fields::number("creaseAngle", &LineStyle::creaseAngle, between(0, 180), "degrees between face normals that make a crease", "degrees"),
    fields::number("depthThreshold", &LineStyle::depthThreshold, between(1e-6, 1e6), "a depth jump relative to the distance from the eye",
                   "(a depth jump relative to the distance from the eye)"),
    fields::integer("quality", &LineStyle::quality, between(1, 4), "the edge search runs on a grid of pixel/quality spacing"),
    fields::flag("creaseOnSmooth", &LineStyle::creaseOnSmooth,
                 "creases by face angle on smooth-shaded edges too; false: only where the shading normal breaks"),
    fields::number("minLength", &LineStyle::minLength, between(0, 1e6), "strokes shorter than this along the stroke are dropped", "pixels"),
    fields::integer("priority", &LineStyle::priority, anyFinite(), "an object's own block: on an edge two styles share, the higher draws it"),
};

}  // namespace celray
