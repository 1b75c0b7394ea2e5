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

std::string writeInstanceScene(const std::string& folder, std::size_t objects) {
    const TriangleMesh mesh = makeSphere(glm::vec3(0.0f), 1.0f, 64, 71);  // 2 * 64 * 70 = 8,960 triangles
    writePly((fs::path(folder) / "sphere-9k.ply").string(), mesh, true);
    const std::size_t side = std::size_t(std::ceil(std::sqrt(double(objects))));
    const double spacing = 2.5, extent = double(side) * spacing / 2.0;
    std::string text;
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "{\"image\": {\"width\": 1920, \"height\": 1080}, \"camera\": {\"eye\": [0, %.9g, %.9g], \"target\": [0, 0, 0], "
                  "\"up\": [0, 1, 0], \"fovy\": 45, \"near\": 0.1, \"far\": %.9g}, \"light\": {\"position\": [%.9g, %.9g, %.9g, 1]}, "
                  "\"objects\": [\n",
                  1.2 * extent, 1.6 * extent, 6.0 * extent, extent, 3.0 * extent, 2.0 * extent);
    text += buffer;
    for (std::size_t i = 0; i < objects; ++i) {
        const double x = (double(i % side) - double(side) / 2.0) * spacing, z = (double(i / side) - double(side) / 2.0) * spacing;
        std::snprintf(buffer, sizeof buffer, "{\"mesh\": \"sphere-9k.ply\", \"translate\": [%.9g, 0, %.9g]}%s\n", x, z,
                      i + 1 < objects ? "," : "");
        text += buffer;
    }
    text += "]}\n";
    const std::string path = (fs::path(folder) / ("instances-" + countLabel(objects) + ".json")).string();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file || std::fwrite(text.data(), 1, text.size(), file) != text.size() || std::fclose(file) != 0)
        throw Error(path + ": cannot write the bench scene");
    return path;
}

ScratchFolder::ScratchFolder() {
    std::random_device device;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path candidate = fs::temp_directory_path() / ("celray-bench-" + std::to_string(device()));
        std::error_code ec;
        if (fs::create_directory(candidate, ec)) {
            path_ = candidate.string();
            registered_ = std::make_unique<RegisteredTemporary>(path_, RegisteredTemporary::Kind::ScratchFolder);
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
