#include "toon/base/paths.hpp"

#include <cctype>
#include <filesystem>

namespace celray {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace celray
