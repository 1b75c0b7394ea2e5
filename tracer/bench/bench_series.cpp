#include "tracer/bench/bench_series.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>

namespace celray::bench {

namespace fs = std::filesystem;

std::vector<std::size_t> parseSeries(const std::string& text) {
    std::vector<std::size_t> counts;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const std::size_t comma = text.find(',', begin);
        const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        auto fail = [&] {
            throw Error("--series " + text + ": \"" + item + "\" is not a triangle count (e.g. 10k,100k,1m,10m; 100 to 200m)");
        };
        if (item.empty()) fail();
        double scale = 1.0;
        std::string number = item;
        const char last = char(std::tolower(static_cast<unsigned char>(item.back())));
        if (last == 'k' || last == 'm') {
            scale = last == 'k' ? 1e3 : 1e6;
            number.pop_back();
        }
        std::size_t used = 0;
        double value = 0.0;
        try {
            value = std::stod(number, &used);
        } catch (const std::exception&) {
            fail();
        }
        if (used != number.size() || !std::isfinite(value)) fail();
        const double count = std::round(value * scale);
        if (count < 100.0 || count > 200e6) fail();
        counts.push_back(std::size_t(count));
        if (comma == std::string::npos) break;
        begin = comma + 1;
    }
    return counts;
}

std::string countLabel(std::size_t count) {
    char buffer[32];
    auto scaled = [&](double value, const char* suffix) {
        std::snprintf(buffer, sizeof buffer, value == std::floor(value) ? "%.0f%s" : "%.3g%s", value, suffix);
        return std::string(buffer);
    };
    if (count >= 1000000) return scaled(double(count) / 1e6, "m");
    if (count >= 1000) return scaled(double(count) / 1e3, "k");
    return std::to_string(count);
}

SeriesMesh writeSeriesMesh(const std::string& folder, std::size_t triangles) {
    const TriangleMesh mesh = makeSphereWithTriangles(triangles);
    SeriesMesh out;
    out.path = (fs::path(folder) / ("sphere-" + countLabel(triangles) + ".ply")).string();
    out.triangles = mesh.triangleCount();
    writePly(out.path, mesh, true);
    return out;
}

ScratchFolder::ScratchFolder() {
    std::random_device device;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path candidate = fs::temp_directory_path() / ("celray-bench-" + std::to_string(device()));
        std::error_code ec;
        if (fs::create_directory(candidate, ec)) {
            path_ = candidate.string();
            return;
        }
    }
    throw Error("cannot create a temporary folder for the bench meshes under " + fs::temp_directory_path().string());
}

ScratchFolder::~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

}  // namespace celray::bench
