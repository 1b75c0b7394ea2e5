#pragma once
// Feature lines: outlines, creases, depth and material boundaries and contours drawn at a chosen width in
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
    // The visible boundary between surface facing the eye and surface facing away, at a mesh edge
    // (welded by position) whose two faces lie on one side of it in the image: inside an object where
    // it folds behind itself, with or without a depth jump, and at its outline. A crossing that is
    // a contour is one whatever else it is, but a drawn outline; depth keeps the other occlusions
    // (an open border in front of the surface, parts of one mesh that pass through each other).
    kLineContour = 16,
    kLineAllKinds = 31,
    // A style's kinds unless it names them: every kind but contour, as before contour existed (the
    // cel preset adds it, ToonPreset::lineKinds).
    kLineDefaultKinds = kLineOutline | kLineCrease | kLineDepth | kLineMaterial,
};

// The scene-file names of the kinds, in bit order ("outline", "crease", "depth", "material", "contour").
const char* lineKindName(LineKind kind);

struct LineStyle {
    bool enabled = false;               // "lines": false, or no block at all, draws nothing
    float width = 2.0f;                 // full width in pixels of the output image
    glm::vec3 color{0.0f};
    std::uint8_t kinds = kLineDefaultKinds;
    float creaseAngle = 30.0f;          // degrees between face normals
    float depthThreshold = 0.05f;       // relative to the distance from the eye
    int quality = 1;                    // 1-4: the edge search runs on a grid of pixel/quality spacing
    // The width by depth (Pencil+'s reduction): `width` up to nearDistance from the eye, farWidth
    // from farDistance on, linear between (a step at nearDistance when farDistance is not beyond
    // it). farWidth 0: `width` at every depth.
    float farWidth = 0.0f;
    float nearDistance = 0.0f;
    float farDistance = 0.0f;
    float taper = 0.0f;  // pixels along a stroke over which it narrows to nothing at a free end; 0: none
    int priority = 0;                   // on an edge two styles share, the higher priority draws it
    // A crease where the faces turn also on edges the shading is smooth across (today's creases by
    // face angle alone); false: only where the shading normal breaks (a hard edge, split normals).
    bool creaseOnSmooth = false;
    float minLength = 3.0f;             // strokes shorter than this, in pixels along the stroke, are dropped
    // The surface's lines are drawn where a mirror or a glass shows it too, at this width in the
    // image (traced only; the reflected lines' ink weighted by the mirror's or glass's share).
    bool inReflections = true;

    bool reducesWithDepth() const { return farWidth > 0.0f; }
    // The full width, pixels, of a line whose surface lies `distance` from the eye.
    float widthAt(float distance) const {
        if (!reducesWithDepth() || distance <= nearDistance) return width;
        if (distance >= farDistance) return farWidth;
        return width + (farWidth - width) * ((distance - nearDistance) / (farDistance - nearDistance));
    }
    float widest() const { return farWidth > width ? farWidth : width; }
};

// The keys of a "lines" block (parameter_table.hpp); priority only in an object's own block.
inline constexpr std::array<Field<LineStyle>, 15> kLineFields = {
    fields::flag("enabled", &LineStyle::enabled, "false draws no lines (a block given turns them on)"),
    fields::number("width", &LineStyle::width, between(0.25, 64), "full width in pixels of the output image", "pixels"),
    fields::color("color", &LineStyle::color, between(0, 1), "the line's colour; it covers the shading by its coverage"),
    fields::custom<LineStyle>("kinds", FieldType::List, "which lines: any of outline, crease, depth, material, contour"),
    fields::number("creaseAngle", &LineStyle::creaseAngle, between(0, 180), "degrees between face normals that make a crease", "degrees"),
    fields::number("depthThreshold", &LineStyle::depthThreshold, between(1e-6, 1e6), "a depth jump relative to the distance from the eye",
                   "(a depth jump relative to the distance from the eye)"),
    fields::integer("quality", &LineStyle::quality, between(1, 4), "the edge search runs on a grid of pixel/quality spacing"),
    fields::number("farWidth", &LineStyle::farWidth, between(0, 64),
                   "the width at farDistance and beyond (the width by depth); 0 keeps width at every depth", "pixels"),
    fields::number("nearDistance", &LineStyle::nearDistance, between(0, 1e9), "up to this distance from the eye the width is width",
                   "scene units"),
    fields::number("farDistance", &LineStyle::farDistance, between(0, 1e9), "from this distance from the eye on the width is farWidth",
                   "scene units"),
    fields::number("taper", &LineStyle::taper, between(0, 10000), "length along a stroke over which it narrows to nothing at a free end",
                   "pixels"),
    fields::flag("creaseOnSmooth", &LineStyle::creaseOnSmooth,
                 "creases by face angle on smooth-shaded edges too; false: only where the shading normal breaks"),
    fields::number("minLength", &LineStyle::minLength, between(0, 1e6), "strokes shorter than this along the stroke are dropped", "pixels"),
    fields::flag("inReflections", &LineStyle::inReflections,
                 "the surface's lines are drawn where a mirror or a glass shows it too (traced only); false: not there"),
    fields::integer("priority", &LineStyle::priority, anyFinite(), "an object's own block: on an edge two styles share, the higher draws it"),
};

}  // namespace celray
