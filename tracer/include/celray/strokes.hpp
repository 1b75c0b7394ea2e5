#pragma once
// The visible feature lines as vector strokes (celray render --svg FILE, celray.render_svg): the
// contour, crease, border and material edges of each object's mesh, welded by position, chained into
// polylines, projected to the image and cut where they pass behind a surface, as Embree's occlusion
// rays see it.
//
//     celray::TraceScene traced(scene);
//     std::vector<celray::Stroke> strokes = celray::visibleStrokes(scene, traced);
//     celray::writeSvg(scene, strokes, "lines.svg");
//
// Each object's line style decides which kinds it draws (contour, outline or depth: contour;
// outline: border; crease; material), their width and colour. The strokes depend only on the scene, never on
// the thread count.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray {

enum class StrokeKind : std::uint8_t {
    Contour,   // one adjacent face towards the eye, the other away from it
    Crease,    // a hard shading edge whose faces meet at more than creaseAngle
    Border,    // an edge with no triangle across (or a non-manifold one)
    Material,  // two material slots meet
};
inline constexpr int kStrokeKindCount = 4;
const char* strokeKindName(StrokeKind kind);  // "contour", "crease", "border", "material"

struct Stroke {
    StrokeKind kind = StrokeKind::Contour;
    std::uint32_t object = 0;        // index into Scene::objects: its style draws the stroke
    std::vector<glm::dvec2> points;  // pixels of the output image, origin top-left (SVG's)
    bool closed = false;             // the last point joins the first
};

struct StrokeStats {
    std::size_t edges = 0;    // mesh edges of a drawn kind, before visibility
    std::size_t chains = 0;   // the polylines they were chained into
    std::size_t rays = 0;     // occlusion rays
    double seconds = 0.0;
};

// The visible strokes, in a fixed order: by object, kind, then chain. `traced` is this scene's
// geometry; the camera and styles are read now. Throws Error("render interrupted") on cancel.
std::vector<Stroke> visibleStrokes(const Scene& scene, const TraceScene& traced, const RenderOptions& options = {},
                                   StrokeStats* stats = nullptr);

// The SVG document of the strokes: the image size as its viewBox, one group per kind, each stroke
// with its object's line width and colour.
std::string svgDocument(const Scene& scene, const std::vector<Stroke>& strokes);

// Writes svgDocument atomically; throws Error("<path>: ...") when it cannot.
void writeSvg(const Scene& scene, const std::vector<Stroke>& strokes, const std::string& path);

}  // namespace celray
