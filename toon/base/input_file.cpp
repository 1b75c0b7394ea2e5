#include "toon/base/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <celray/error.hpp>

namespace celray {

void requireReadableFile(const std::string& path, const char* kind) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw fileError(path, std::string("cannot open ") + kind + " file (" + std::strerror(errno) + ")");
    if (S_ISDIR(st.st_mode)) throw fileError(path, std::string("is a folder, not a ") + kind + " file");
    if (!S_ISREG(st.st_mode))
        throw fileError(path, std::string("is not a regular file (a pipe, socket or device); celray reads ") + kind +
                                  " files from disk");
    // Opening a regular file cannot block; this is the test that tells a permission problem apart.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw fileError(path, std::string("cannot open ") + kind + " file (" + std::strerror(errno) + ")");
    ::close(fd);
}

std::string readTextFile(const std::string& path, const char* kind) {
    requireReadableFile(path, kind);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fileError(path, std::string("cannot open ") + kind + " file (" + std::strerror(errno) + ")");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw fileError(path, std::string("error while reading the ") + kind + " file");
    return text.str();
}

}  // namespace celray
