#include "tracer/bench/bench_report.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"

namespace celray::bench {

namespace {

std::string printf1(const char* format, double value) {
    if (!std::isfinite(value)) return "-";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

std::string milliseconds(double seconds) {
    const double ms = seconds * 1e3;
    return printf1(ms < 10.0 ? "%.2f" : ms < 1000.0 ? "%.1f" : "%.0f", ms);
}
std::string milliseconds(const TimingSummary& t) { return t.valid() ? milliseconds(t.median) : "-"; }
std::string ratio(double a, double b) { return b > 0.0 ? printf1("%.2f", a / b) : "-"; }
// "-" for a scene without textures, which the bench does not time twice.
std::string texturedRatio(const TimingSummary& textured, const TimingSummary& untextured) {
    return textured.valid() && untextured.valid() ? ratio(textured.median, untextured.median) : "-";
}
std::string megabytes(std::size_t bytes) { return printf1("%.1f", double(bytes) / (1024.0 * 1024.0)); }
std::string mrays(std::size_t rays, double seconds) { return seconds > 0.0 ? printf1("%.1f", double(rays) / seconds * 1e-6) : "-"; }
double rasterSeconds(const BenchCase& c) { return c.raster.available ? c.raster.frameSeconds : NAN; }
std::size_t residentForScene(const BenchCase& c) {
    return c.setupPeakBytes > c.baselineBytes ? c.setupPeakBytes - c.baselineBytes : 0;
}

struct Row {
    std::string name;
    std::function<std::string(const BenchCase&)> value;
    std::string target;
};

// Load throughput of the case's mesh files: bytes and triangles over the median load, which is
// what a user's large binary PLY or STL costs before anything is traced.
std::vector<Row> loadThroughputRows() {
    auto per = [](double amount, const TimingSummary& t) { return t.valid() && t.median > 0.0 ? printf1("%.1f", amount / t.median) : "-"; };
    return {
        {"  load, mesh files (MB/s)", [per](const BenchCase& c) { return per(double(c.meshFileBytes) / 1e6, c.load); }, ""},
        {"  load (M triangles/s)", [per](const BenchCase& c) { return per(double(c.triangles) / 1e6, c.load); }, ""},
    };
}

std::vector<Row> tableRows() {
    std::vector<Row> rows = {
        {"triangles", [](const BenchCase& c) { return std::to_string(c.triangles); }, ""},
        {"image", [](const BenchCase& c) { return std::to_string(c.width) + "x" + std::to_string(c.height); }, ""},
        {"load (ms)", [](const BenchCase& c) { return milliseconds(c.load); }, ""},
        {"  of which topology summary", [](const BenchCase& c) { return milliseconds(c.topology); }, ""},
        {"normals, loader (ms)", [](const BenchCase& c) { return milliseconds(c.normals); }, "<= 5000 at 10m (--weld --smooth-angle)"},
        {"normals, computed (ms)", [](const BenchCase& c) { return milliseconds(c.normalsComputed); }, ""},
        // With --weld --smooth-angle the loader's normals are the weld and auto smooth (issue target: 3x).
        {"  normals, loader / computed", [](const BenchCase& c) { return ratio(c.normals.median, c.normalsComputed); },
         "<= 3 at 1m (--weld --smooth-angle)"},
        {"bvh build (ms)", [](const BenchCase& c) { return milliseconds(c.bvh); }, ""},
        {"load + normals (ms)", [](const BenchCase& c) { return milliseconds(c.load.median + c.normals.median); }, "<= 500 at 1m"},
        {"load + normals + bvh (ms)",
         [](const BenchCase& c) { return milliseconds(c.load.median + c.normals.median + c.bvh.median); }, "<= 1200 at 1m"},
        {"primary, rtcIntersect1 (ms)", [](const BenchCase& c) { return milliseconds(c.single); }, ""},
        {"primary, rtcIntersect16: limit (ms)", [](const BenchCase& c) { return milliseconds(c.limit); }, ""},
        {"render: trace+shade+fb (ms)", [](const BenchCase& c) { return milliseconds(c.render); }, ""},
        {"render, framebuffer kept (ms)", [](const BenchCase& c) { return milliseconds(c.renderReused); }, ""},
        {"render with shadows (ms)", [](const BenchCase& c) { return milliseconds(c.shadows); }, ""},
        {"render with lines, 2 px (ms)", [](const BenchCase& c) { return milliseconds(c.lines); }, ""},
        {"raster frame (ms)", [](const BenchCase& c) { return c.raster.available ? milliseconds(c.raster.frameSeconds) : "n/a"; }, ""},
        {"render / limit", [](const BenchCase& c) { return ratio(c.render.median, c.limit.median); }, "<= 1.10 at 1m"},
        {"  same, CPU time", [](const BenchCase& c) { return ratio(c.renderCpu.median, c.limitCpu.median); }, ""},
        {"render kept fb / limit", [](const BenchCase& c) { return ratio(c.renderReused.median, c.limit.median); }, ""},
        {"shadows / limit", [](const BenchCase& c) { return ratio(c.shadows.median, c.limit.median); }, "<= 2.2"},
        {"  same, CPU time", [](const BenchCase& c) { return ratio(c.shadowsCpu.median, c.limitCpu.median); }, ""},
        {"lines / render", [](const BenchCase& c) { return ratio(c.lines.median, c.render.median); }, "<= 1.6 at 1m, <= 2.5 at 100k objects"},
        {"  same, CPU time", [](const BenchCase& c) { return ratio(c.linesCpu.median, c.renderCpu.median); }, ""},
        {"general model / seed", [](const BenchCase& c) { return ratio(c.general.median, c.render.median); }, "<= 1.05 at 1m"},
        {"  same, CPU time", [](const BenchCase& c) { return ratio(c.generalCpu.median, c.renderCpu.median); }, ""},
        {"intersect1 / intersect16", [](const BenchCase& c) { return ratio(c.single.median, c.limit.median); }, ">= 3"},
        {"  same, CPU time", [](const BenchCase& c) { return ratio(c.singleCpu.median, c.limitCpu.median); }, ""},
        {"raster / render", [](const BenchCase& c) { return c.raster.available ? ratio(rasterSeconds(c), c.render.median) : "n/a"; },
         ">= 10 at 1m"},
        {"textured / untextured, 1 sample", [](const BenchCase& c) { return texturedRatio(c.textured[0], c.untextured[0]); }, "<= 1.5"},
        {"  same, CPU time", [](const BenchCase& c) { return texturedRatio(c.texturedCpu[0], c.untexturedCpu[0]); }, ""},
        {"textured / untextured, 3x3", [](const BenchCase& c) { return texturedRatio(c.textured[1], c.untextured[1]); }, "<= 1.5"},
        {"  same, CPU time", [](const BenchCase& c) { return texturedRatio(c.texturedCpu[1], c.untexturedCpu[1]); }, ""},
        {"--aov frame+files / plain", [](const BenchCase& c) { return ratio(c.passesFrame.median, c.plainFrame.median); }, "<= 2.5"},
        {"  same, CPU time", [](const BenchCase& c) { return ratio(c.passesFrameCpu.median, c.plainFrameCpu.median); }, ""},
        {"limit: 1 thread / 2 threads", [](const BenchCase& c) { return ratio(c.limitOne.median, c.limitTwo.median); }, ""},
        {"render: 1 thread / 2 threads", [](const BenchCase& c) { return ratio(c.renderOne.median, c.renderTwo.median); }, ">= 1.90 at 1m"},
        {"Mrays/s, limit", [](const BenchCase& c) { return mrays(c.primaryRays, c.limit.median); }, ""},
        {"Mrays/s, intersect1", [](const BenchCase& c) { return mrays(c.primaryRays, c.single.median); }, ""},
        {"Mrays/s, render", [](const BenchCase& c) { return mrays(c.primaryRays, c.render.median); }, ""},
        {"Mrays/s, render with shadows", [](const BenchCase& c) { return mrays(c.primaryRays + c.shadowRays, c.shadows.median); }, ""},
        {"shadow rays", [](const BenchCase& c) { return std::to_string(c.shadowRays); }, ""},
        {"line rays", [](const BenchCase& c) { return std::to_string(c.lineRays); }, ""},
        {"mesh arrays (MiB)", [](const BenchCase& c) { return megabytes(c.meshBytes); }, ""},
        {"embree: built / peak (MiB)", [](const BenchCase& c) { return megabytes(c.embreeBytes) + " / " + megabytes(c.embreePeakBytes); }, ""},
        {"RSS before load (MiB)", [](const BenchCase& c) { return megabytes(c.baselineBytes); }, ""},
        {"peak RSS load+bvh, above that (MiB)", [](const BenchCase& c) { return megabytes(residentForScene(c)); }, ""},
        {"  / (mesh arrays + embree built)",
         [](const BenchCase& c) { return ratio(double(residentForScene(c)), double(c.meshBytes + c.embreeBytes)); }, "<= 1.3"},
        {"peak RSS, whole case (MiB)", [](const BenchCase& c) { return megabytes(c.peakBytes); }, ""},
    };
    const auto load = std::find_if(rows.begin(), rows.end(), [](const Row& r) { return r.name == "load (ms)"; });
    const std::vector<Row> throughput = loadThroughputRows();
    rows.insert(load + 1, throughput.begin(), throughput.end());
    return rows;
}

std::string padRight(const std::string& s, std::size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }
std::string padLeft(const std::string& s, std::size_t width) { return s.size() >= width ? s : std::string(width - s.size(), ' ') + s; }

std::string csvNumber(double value) { return std::isfinite(value) ? printf1("%.6g", value) : "NA"; }
std::string csvSeconds(const TimingSummary& t) { return t.valid() ? csvNumber(t.median) : "NA"; }

std::size_t columnNumber(const std::string& name) {
    const auto& columns = csvColumns();
    return std::size_t(std::find(columns.begin(), columns.end(), name) - columns.begin()) + 1;  // gnuplot counts from 1
}

}  // namespace

std::string formatTable(const std::vector<BenchCase>& cases, bool withTargets) {
    const std::vector<Row> rows = tableRows();
    std::size_t nameWidth = 6;
    for (const Row& row : rows) nameWidth = std::max(nameWidth, row.name.size());
    std::vector<std::vector<std::string>> cells(rows.size());
    std::vector<std::size_t> widths(cases.size(), 0);
    for (std::size_t c = 0; c < cases.size(); ++c) widths[c] = std::max<std::size_t>(8, cases[c].label.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        for (std::size_t c = 0; c < cases.size(); ++c) {
            cells[r].push_back(rows[r].value(cases[c]));
            widths[c] = std::max(widths[c], cells[r].back().size());
        }
    }
    std::ostringstream out;
    out << padRight("case", nameWidth);
    for (std::size_t c = 0; c < cases.size(); ++c) out << "  " << padLeft(cases[c].label, widths[c]);
    out << (withTargets ? "  target\n" : "\n");
    for (std::size_t r = 0; r < rows.size(); ++r) {
        out << padRight(rows[r].name, nameWidth);
        for (std::size_t c = 0; c < cases.size(); ++c) out << "  " << padLeft(cells[r][c], widths[c]);
        if (withTargets && !rows[r].target.empty()) out << "  " << rows[r].target;
        out << "\n";
    }
    return out.str();
}

const std::vector<std::string>& csvColumns() {
    static const std::vector<std::string> columns = {
        "case", "triangles", "width", "height", "threads", "load_s", "normals_s", "normals_computed_s", "topology_s", "bvh_s",
        "intersect1_s", "limit_intersect16_s", "render_s", "render_kept_fb_s", "render_shadows_s", "limit_1thread_s",
        "limit_2threads_s", "render_1thread_s", "render_2threads_s", "raster_frame_s", "intersect1_cpu_s", "limit_cpu_s",
        "render_cpu_s", "render_shadows_cpu_s", "primary_rays", "shadow_rays",
        "mesh_bytes", "embree_bytes", "embree_peak_bytes", "rss_before_bytes", "rss_peak_setup_bytes", "rss_peak_bytes",
        "render_lines_s", "render_lines_cpu_s", "line_rays", "mesh_file_bytes"};
    return columns;
}

std::string formatCsv(const std::vector<BenchCase>& cases) {
    std::ostringstream out;
    const auto& columns = csvColumns();
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << "\n";
    for (const BenchCase& c : cases) {
        out << c.label << ',' << c.triangles << ',' << c.width << ',' << c.height << ',' << c.threads << ','
            << csvSeconds(c.load) << ',' << csvSeconds(c.normals) << ',' << csvNumber(c.normalsComputed) << ','
            << csvNumber(c.topology) << ',' << csvSeconds(c.bvh) << ',' << csvSeconds(c.single) << ',' << csvSeconds(c.limit)
            << ',' << csvSeconds(c.render) << ',' << csvSeconds(c.renderReused) << ',' << csvSeconds(c.shadows) << ','
            << csvSeconds(c.limitOne) << ',' << csvSeconds(c.limitTwo) << ',' << csvSeconds(c.renderOne) << ','
            << csvSeconds(c.renderTwo) << ',' << csvNumber(rasterSeconds(c)) << ',' << csvSeconds(c.singleCpu) << ','
            << csvSeconds(c.limitCpu) << ',' << csvSeconds(c.renderCpu) << ',' << csvSeconds(c.shadowsCpu) << ',' << c.primaryRays
            << ',' << c.shadowRays
            << ',' << c.meshBytes << ',' << c.embreeBytes << ',' << c.embreePeakBytes << ',' << c.baselineBytes << ','
            << c.setupPeakBytes << ',' << c.peakBytes << ',' << csvSeconds(c.lines) << ',' << csvSeconds(c.linesCpu) << ','
            << c.lineRays << ',' << c.meshFileBytes << "\n";
    }
    return out.str();
}

std::string writePlot(const std::string& pngPath, const std::string& csvPath, const std::vector<BenchCase>& cases,
                      const std::string& note) {
    if (cases.empty()) return "no cases to plot";
    std::string rasterTitle = "raster frame";
    bool anyRaster = false;
    for (const BenchCase& c : cases) {
        if (!c.raster.available) continue;
        anyRaster = true;
        rasterTitle = "raster frame (" + c.raster.device.substr(0, c.raster.device.find_first_of(" ,")) + ")";
        break;
    }
    const BenchCase& first = cases.front();
    auto quoted = [](std::string s) {
        std::string out = "'";
        for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
        return out + "'";
    };
    auto series = [&](const std::string& column, const std::string& title, const std::string& style) {
        return quoted(csvPath) + " using " + std::to_string(columnNumber("triangles")) + ":($" +
               std::to_string(columnNumber(column)) + "*1000) with linespoints " + style + " title " + quoted(title);
    };
    std::ostringstream script;
    script << "set terminal pngcairo size 960,600 font 'sans,11'\n"
           << "set output " << quoted(temporaryPathFor(pngPath)) << "\n"
           << "set datafile separator ','\nset datafile missing 'NA'\n"
           << "set logscale xy\nset grid xtics ytics mxtics mytics\nset key top left\nset tmargin 4\n"
           << "set format x '10^{%L}'\nset xlabel 'triangles'\nset ylabel 'frame time (ms)'\n"
           << "set title " << quoted("celray bench: " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                                     ", one primary ray per pixel, " + std::to_string(first.threads) + " threads, median")
           << " noenhanced\n";
    // One triangle count (a single scene) is an empty x range to gnuplot, which then warns and picks
    // one itself: give it a range around the point instead.
    std::size_t fewest = first.triangles, most = first.triangles;
    for (const BenchCase& c : cases) {
        fewest = std::min(fewest, c.triangles);
        most = std::max(most, c.triangles);
    }
    if (fewest == most) script << "set xrange [" << double(fewest) / 2.0 << ":" << double(most) * 2.0 << "]\n";
    if (!note.empty()) script << "set label 1 " << quoted(note) << " at graph 0.5, graph 1.02 center noenhanced font 'sans,9'\n";
    script
           << "plot " << series("render_s", "traced frame (trace + shade + framebuffer)", "lw 2 pt 7") << ", \\\n  "
           << series("render_shadows_s", "traced frame with shadows", "lw 2 pt 5") << ", \\\n  "
           << series("limit_intersect16_s", "Embree limit (rtcIntersect16, same rays)", "lw 1 pt 6 dt 2") << ", \\\n  "
           << series("intersect1_s", "rtcIntersect1 per ray", "lw 1 pt 4 dt 3");
    if (anyRaster) script << ", \\\n  " << series("raster_frame_s", rasterTitle, "lw 2 pt 9");
    script << "\n";
    // gnuplot's own chatter goes to a file beside the plot: nothing of it reaches the user's terminal
    // unless it failed, and then its first line says why. The PNG is written as every output is:
    // to the temporary, renamed only once gnuplot finished (writeAtomically).
    std::string problem;
    try {
        writeAtomically(pngPath, [&](const std::string&) {
            const std::string log = pngPath + ".gnuplot-log";
            std::FILE* gnuplot = ::popen(("gnuplot >" + quoted(log) + " 2>&1").c_str(), "w");
            if (!gnuplot) throw Error("cannot start gnuplot");
            const std::string text = script.str();
            std::fwrite(text.data(), 1, text.size(), gnuplot);
            const int status = ::pclose(gnuplot);
            std::string firstLine;
            if (std::FILE* in = std::fopen(log.c_str(), "r")) {
                char line[256] = {};
                if (std::fgets(line, sizeof line, in)) firstLine = line;
                std::fclose(in);
                if (!firstLine.empty() && firstLine.back() == '\n') firstLine.pop_back();
            }
            std::remove(log.c_str());
            if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
                if (WIFEXITED(status) && WEXITSTATUS(status) == 127) throw Error("gnuplot is not installed (Debian package gnuplot-nox)");
                throw Error("gnuplot failed" + (firstLine.empty() ? std::string() : ": " + firstLine));
            }
        });
    } catch (const Error& e) {
        problem = e.what();
    }
    return problem;
}

}  // namespace celray::bench
