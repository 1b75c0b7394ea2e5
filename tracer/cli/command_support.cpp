#include "tracer/cli/command_support.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include <unistd.h>

#include <celray/image_file.hpp>
#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/cli/usage_error.hpp"

#include <unordered_set>

namespace celray::cli {

bool samePath(const std::string& a, const std::string& b) {
    std::error_code ec1, ec2;
    const auto pa = std::filesystem::weakly_canonical(a, ec1);
    const auto pb = std::filesystem::weakly_canonical(b, ec2);
    if (!ec1 && !ec2 && pa == pb) return true;
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec);  // two links of one existing file
}

void parseSize(const std::string& text, int& width, int& height) {
    const auto x = text.find_first_of("xX");
    try {
        if (x == std::string::npos) throw std::invalid_argument("");
        std::size_t used = 0;
        const long long w = std::stoll(text.substr(0, x), &used);
        if (used != x) throw std::invalid_argument("");
        const std::string rest = text.substr(x + 1);
        const long long h = std::stoll(rest, &used);
        if (used != rest.size()) throw std::invalid_argument("");
        if (w <= 0 || h <= 0 || w > (1 << 30) || h > (1 << 30)) throw std::out_of_range("");
        width = int(w);
        height = int(h);
    } catch (const std::exception&) {
        throw UsageError("--size " + text + ": expected WIDTHxHEIGHT with positive integers, e.g. 1920x1080");
    }
    // Checked here, not with the scene, so the message blames the option rather than the scene file.
    if (width > kMaxImageSide || height > kMaxImageSide)
        throw UsageError("--size " + text + ": larger than the limit of " + std::to_string(kMaxImageSide) + " pixels a side");
}

void refuseToOverwriteInputs(const std::string& output, const Scene& scene) {
    // Meshes first: a bare mesh is also the scene's source, and is a mesh to the user.
    // Each mesh once, however many objects share it (a path lookup per object is seconds at 100k).
    std::unordered_set<const TriangleMesh*> seen;
    for (const SceneObject& object : scene.objects)
        if (object.mesh && seen.insert(object.mesh.get()).second && samePath(output, object.mesh->source))
            throw fileError(output, "refusing to write over an input mesh file");
    if (samePath(output, scene.source)) throw fileError(output, "refusing to write over the input scene file");
}

void StageTimer::print(bool enabled) const {
    if (!enabled) return;
    std::string line = "celray: times:";
    char buffer[64];
    for (const auto& [stage, seconds] : stages_) {
        std::snprintf(buffer, sizeof buffer, " %s %.3f s,", stage.c_str(), seconds);
        line += buffer;
    }
    if (!stages_.empty()) line.pop_back();
    std::fprintf(stderr, "%s\n", line.c_str());
}


void printWarnings(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) ProgressLine::note("warning: " + w);
}

void noteIgnoredKeys(const LoadedScene& loaded, bool verbose) {
    if (!verbose || loaded.ignoredKeys.empty()) return;
    std::string keys;
    for (const std::string& key : loaded.ignoredKeys)
        if (!(key == "light.color" && loaded.scene.toon.model))  // the general toon model reads it (--preset cel)
            keys += (keys.empty() ? "" : ", ") + key;
    if (keys.empty()) return;
    ProgressLine::note("note: " + echoed(loaded.scene.source) + ": the " + loaded.scene.toon.name + " preset ignores " + keys +
                       " (later presets may use them)");
}

}  // namespace celray::cli
