#include <celray/lines.hpp>

#include "toon/shading/setting_names.hpp"

namespace celray {

namespace {
struct KindName {
    LineKind kind;
    const char* name;
};
constexpr KindName kKindNames[] = {
    {kLineOutline, "outline"},
    {kLineCrease, "crease"},
    {kLineDepth, "depth"},
    {kLineMaterial, "material"},
    {kLineContour, "contour"},
};
}  // namespace

const char* lineKindName(LineKind kind) {
    for (const KindName& k : kKindNames)
        if (k.kind == kind) return k.name;
    return "none";
}

LineKind parseLineKind(const std::string& name) {
    for (const KindName& k : kKindNames)
        if (name == k.name) return k.kind;
    return kLineNone;
}

}  // namespace celray
