#pragma once
// Base64 (RFC 4648, with padding) for the data: URIs that make report.html self-contained.
#include <cstdint>
#include <string>
#include <vector>

namespace celray {

std::string base64Encode(const std::vector<std::uint8_t>& bytes);

}  // namespace celray
