// celray::svgDocument and writeSvg (celray/strokes.hpp). SVG is plain text with a handful of
// elements here, so it is written directly, no XML library: numbers are formatted by hand (fixed
// hundredths of a pixel, never the locale's decimal comma), so the bytes depend only on the strokes.
#include <celray/strokes.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "toon/base/atomic_file.hpp"
#include "toon/image/image8_encoding.hpp"

namespace celray {

namespace {

void appendNumber(std::string& out, double value) {
    const long long hundredths = std::llround(std::clamp(value, -1e12, 1e12) * 100.0);
    const unsigned long long magnitude = hundredths < 0 ? 0ull - (unsigned long long)(hundredths) : (unsigned long long)(hundredths);
    if (hundredths < 0) out += '-';
    out += std::to_string(magnitude / 100);
    const unsigned fraction = unsigned(magnitude % 100);
    if (fraction != 0) {
        out += '.';
        out += char('0' + fraction / 10);
        if (fraction % 10) out += char('0' + fraction % 10);
    }
}

// The style's colour as the image's bytes would have it (sRGB-encoded when the image is).
std::string hexColor(const glm::vec3& color, ColorSpace space) {
    char text[8];
    auto byte = [space](float c) {
        if (space == ColorSpace::Srgb) return unsigned(srgbByte(c));
        return unsigned(std::lround(std::clamp(double(c), 0.0, 1.0) * 255.0));
    };
    std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(color.r), byte(color.g), byte(color.b));
    return text;
}

}  // namespace

std::string svgDocument(const Scene& scene, const std::vector<Stroke>& strokes) {
    const std::string w = std::to_string(scene.image.width), h = std::to_string(scene.image.height);
    std::string out;
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
           " " + h + "\">\n";
    for (int k = 0; k < kStrokeKindCount; ++k) {
        const StrokeKind kind = StrokeKind(k);
        out += std::string("<g id=\"") + strokeKindName(kind) +
               "\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
        for (const Stroke& stroke : strokes) {
            if (stroke.kind != kind || stroke.points.size() < 2 || stroke.object >= scene.objects.size()) continue;
            const SceneObject& object = scene.objects[stroke.object];
            const LineStyle& style = object.lines ? *object.lines : scene.lines;
            out += "<path stroke=\"" + hexColor(style.color, scene.image.colorSpace) + "\" stroke-width=\"";
            appendNumber(out, style.width);
            out += "\" d=\"";
            for (std::size_t i = 0; i < stroke.points.size(); ++i) {
                out += i == 0 ? "M" : " L";
                appendNumber(out, stroke.points[i].x);
                out += ' ';
                appendNumber(out, stroke.points[i].y);
            }
            if (stroke.closed) out += " Z";
            out += "\"/>\n";
        }
        out += "</g>\n";
    }
    out += "</svg>\n";
    return out;
}

void writeSvg(const Scene& scene, const std::vector<Stroke>& strokes, const std::string& path) {
    writeTextFile(path, svgDocument(scene, strokes));
}

}  // namespace celray
