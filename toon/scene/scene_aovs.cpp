#include "toon/scene/scene_aovs.hpp"

#include <algorithm>

#include <celray/aov_passes.hpp>

namespace celray {

void readAovNames(const ObjectReader& r, std::vector<std::string>& out) {
    const json& list = r.at("aovs");
    if (!list.is_array()) r.fail(r.join("aovs"), "expected an array of pass names, got " + ObjectReader::describe(list));
    std::string known;
    for (const char* name : kAovPassNames) known += std::string(known.empty() ? "" : ", ") + name;
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string where = r.join("aovs") + "[" + std::to_string(k) + "]";
        if (!list[k].is_string()) r.fail(where, "expected a pass name, got " + ObjectReader::describe(list[k]));
        const std::string name = list[k].get<std::string>();
        if (!isAovPassName(name)) r.fail(where, "unknown pass \"" + name + "\" (known: " + known + ")");
        if (std::find(out.begin(), out.end(), name) != out.end()) r.fail(where, "pass \"" + name + "\" is listed twice");
        out.push_back(name);
    }
}

}  // namespace celray
