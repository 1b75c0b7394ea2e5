#pragma once
// report.json and report.html of a comparison. The HTML is one self-contained file: its images are
// data: URIs, its one script (the raster/trace A/B toggle) is inline, and it loads nothing, so it
// works opened from disk or mailed around.
#include <cstdint>
#include <string>
#include <vector>

#include <celray/compare.hpp>

namespace celray {

std::string reportJson(const CompareResult& result);

struct EncodedImage {
    std::string title;
    std::string file;                 // the PNG's name next to the report
    std::vector<std::uint8_t> png;    // its bytes, inlined
    int width = 0, height = 0;
};

std::string reportHtml(const CompareResult& result, const std::vector<EncodedImage>& images);

}  // namespace celray
