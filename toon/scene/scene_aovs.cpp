#include "toon/scene/scene_aovs.hpp"

#include <algorithm>

#include <celray/aov_passes.hpp>

namespace celray {

void readAovNames(const ObjectReader& r, std::vector<std::string>& out) {
    const json& list = r.at("aovs");
    if (!list.is_array()) r.fail(r.join("aovs"), "expected an array of pass names, got " + ObjectReader::describe(list));
    // An empty list would mean "no pass" to a reader and "every pass" to the renderer (which takes
    // an empty selection as all of them): refused, so neither is assumed.
    if (list.empty()) r.fail(r.join("aovs"), "empty list; leave the key out for every pass");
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
