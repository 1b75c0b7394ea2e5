#pragma once
// What the bench prints and writes: a table with one column per case (medians, ratios, rates,
// memory), a CSV with one row per case, and a log-log plot of frame time against triangle count
// drawn by gnuplot.
#include <string>
#include <vector>

#include "tracer/bench/bench_case.hpp"

namespace celray::bench {

// `withTargets`: the project's own speed targets in a last column. They are goals for the generated
// sphere series on the project's machine, meaningless next to a user's scene, so only the series
// shows them.
std::string formatTable(const std::vector<BenchCase>& cases, bool withTargets);

// The CSV's columns, in order; times in seconds, sizes in bytes, "NA" where not measured.
const std::vector<std::string>& csvColumns();
std::string formatCsv(const std::vector<BenchCase>& cases);

// Runs gnuplot on the CSV (already written at csvPath). Returns an empty string on success, else
// why no plot was drawn (gnuplot missing or failing); the PNG is then not written.
// `note` goes under the title (the machine's load, for instance).
std::string writePlot(const std::string& pngPath, const std::string& csvPath, const std::vector<BenchCase>& cases,
                      const std::string& note = "");

}  // namespace celray::bench
