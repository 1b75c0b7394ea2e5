#include "toon/base/atomic_file_set.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include <celray/error.hpp>

namespace celray {

namespace fs = std::filesystem;

AtomicFileSet::AtomicFileSet(const std::string& folder, const std::vector<std::string>& names) : folder_(folder), names_(names) {
    removeStaleTemporaries(folder, kTemporaryMarker, "");
    temporary_ = (fs::path(folder) / (std::string(kTemporaryMarker) + std::to_string(::getpid()))).string();
    std::error_code ec;
    fs::remove_all(temporary_, ec);  // this process's own, from an earlier set that failed
    if (!fs::create_directory(temporary_, ec))
        throw fileError(folder, "cannot create a temporary folder there (" + (ec ? ec.message() : std::string("it exists")) + ")");
    // The files before their folder: the interrupt handler removes registered files first.
    for (const std::string& name : names_)
        registered_.push_back(std::make_unique<RegisteredTemporary>(pending(name)));
    registered_.push_back(std::make_unique<RegisteredTemporary>(temporary_, RegisteredTemporary::Kind::Folder));
}

AtomicFileSet::~AtomicFileSet() {
    std::error_code ec;
    fs::remove_all(temporary_, ec);
}

std::string AtomicFileSet::pending(const std::string& name) const { return (fs::path(temporary_) / name).string(); }

std::string AtomicFileSet::target(const std::string& name) const { return (fs::path(folder_) / name).string(); }

std::string AtomicFileSet::namingTargets(const std::string& message) const {
    const std::string from = temporary_ + "/";
    const std::string to = (fs::path(folder_) / "").string();
    std::string named = message;
    for (std::size_t at = named.find(from); at != std::string::npos; at = named.find(from, at + to.size()))
        named.replace(at, from.size(), to);
    return named;
}

void AtomicFileSet::commit() {
    std::error_code ec;
    for (const std::string& name : names_)
        if (!fs::is_regular_file(pending(name), ec)) throw fileError(target(name), "was not written");
    for (const std::string& name : names_)
        if (std::rename(pending(name).c_str(), target(name).c_str()) != 0)
            throw fileError(target(name), std::string("cannot move the finished file into place (") + std::strerror(errno) + ")");
}

}  // namespace celray
