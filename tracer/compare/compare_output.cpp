// writeCompareReport: the comparison's files. The PNGs are written first and read back for the
// HTML, so the page shows exactly the bytes that are on disk. The six files are replaced as a set
// (AtomicFileSet): a failed write or an interrupt leaves the folder's previous set whole.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <celray/compare.hpp>
#include "tracer/compare/compare_report.hpp"
#include <celray/error.hpp>
#include "toon/base/timing.hpp"
#include "toon/base/atomic_file.hpp"
#include "toon/base/atomic_file_set.hpp"
#include <celray/image_file.hpp>

namespace celray {

namespace {

std::vector<std::uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fileError(path, "cannot read back the image just written");
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

void writeCompareReport(const std::string& folder, CompareResult& result) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw fileError(folder, "is not an existing folder");
    const auto start = std::chrono::steady_clock::now();
    AtomicFileSet set(folder, {"raster.png", "trace.png", "diff.png", "side_by_side.png", "report.json", "report.html"});
    auto path = [&](const char* name) { return set.pending(name); };

    struct Output {
        const char* file;
        const char* title;
        const Image8* image;
        bool inline_;
    };
    const Output outputs[] = {
        {"raster.png", "raster (OpenGL)", &result.raster, true},
        {"trace.png", "trace (Embree)", &result.trace, true},
        {"diff.png", "diff, coloured by class", &result.diff, true},
        {"side_by_side.png", "raster | trace | diff", &result.sideBySide, false},
    };
    // PNG encoding is the slow part of the report and the files are independent: one thread each.
    std::vector<std::string> errors(std::size(outputs));
    std::vector<std::thread> writers;
    for (std::size_t i = 0; i < std::size(outputs); ++i)
        writers.emplace_back([&, i] {
            try {
                writeImage(*outputs[i].image, path(outputs[i].file));
            } catch (const std::exception& e) {
                errors[i] = set.namingTargets(e.what());
            }
        });
    for (std::thread& t : writers) t.join();
    for (const std::string& e : errors)
        if (!e.empty()) throw Error(e);

    std::vector<EncodedImage> images;
    for (const Output& o : outputs) {
        if (!o.inline_) continue;
        try {
            images.push_back({o.title, o.file, readBytes(path(o.file)), o.image->width, o.image->height});
        } catch (const Error& e) {
            throw Error(set.namingTargets(e.what()));
        }
    }
    const double seconds = secondsSince(start);
    result.run.timings.emplace_back("write", seconds);
    try {
        writeTextFile(path("report.json"), reportJson(result));
        writeTextFile(path("report.html"), reportHtml(result, images));
    } catch (const Error& e) {
        throw Error(set.namingTargets(e.what()));
    }
    set.commit();
}

std::string compareReportJson(const CompareResult& result) { return reportJson(result); }

}  // namespace celray
