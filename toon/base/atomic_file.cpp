#include "toon/base/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

#include <celray/error.hpp>
#include "toon/base/temporary_registry.hpp"

namespace celray {

namespace fs = std::filesystem;

namespace {

std::string reasonOf(int error) { return error == 0 ? "short write" : std::strerror(error); }

}  // namespace

std::string temporaryPathFor(const std::string& target) {
    const fs::path path(target);
    const std::string name = "." + path.stem().string() + kTemporaryMarker + std::to_string(::getpid()) + path.extension().string();
    return (path.parent_path() / name).string();
}

void writeAtomically(const std::string& target, const std::function<void(const std::string&)>& writeTo) {
    const fs::path path(target);
    removeStaleTemporaries(path.parent_path().string(), "." + path.stem().string() + kTemporaryMarker, path.extension().string());
    const std::string temporary = temporaryPathFor(target);
    const RegisteredTemporary pending(temporary);
    try {
        writeTo(temporary);
    } catch (...) {
        std::remove(temporary.c_str());
        throw;
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw fileError(target, "cannot move the finished file into place (" + reason + ")");
    }
}

void writeWholeFile(const std::string& target, const std::string& file, const void* data, std::size_t size) {
    // Plain POSIX calls, so that every failure keeps its reason (errno) for the message.
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw fileError(target, "cannot write (" + reasonOf(errno) + ")");
    const char* bytes = static_cast<const char*>(data);
    std::size_t done = 0;
    while (done < size) {
        errno = 0;
        const ssize_t n = ::write(fd, bytes + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string reason = reasonOf(errno);
            ::close(fd);
            throw fileError(target, "write failed (" + reason + ")");
        }
        done += std::size_t(n);
    }
    if (::fsync(fd) != 0) {
        const std::string reason = reasonOf(errno);
        ::close(fd);
        throw fileError(target, "write failed (" + reason + ")");
    }
    if (::close(fd) != 0) throw fileError(target, "write failed (" + reasonOf(errno) + ")");
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeAtomically(path, [&](const std::string& temporary) { writeWholeFile(path, temporary, text.data(), text.size()); });
}

}  // namespace celray
