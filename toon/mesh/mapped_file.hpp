#pragma once
// Private to toon/mesh: a file's bytes mapped read-only, for the structure check and the readers that
// parse in place (no copy into a buffer; the page cache is read where it is). Only regular files are
// mapped: a device or FIFO is left unmapped, so nothing reads it.
#include <cstddef>
#include <string>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace celray {

// MAP_POPULATE maps every page of the page cache in one call instead of one fault per page.
class MappedFile {
public:
    explicit MappedFile(const std::string& path) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);  // O_NONBLOCK: opening a FIFO must not wait
        if (fd_ < 0) return;
        struct stat st {};
        if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) return;
        regular_ = true;
        empty_ = st.st_size == 0;
        if (st.st_size <= 0) return;
        size_ = std::size_t(st.st_size);
        void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd_, 0);
        if (p == MAP_FAILED) {
            size_ = 0;
            return;
        }
        data_ = static_cast<const char*>(p);
    }
    ~MappedFile() {
        if (data_) ::munmap(const_cast<char*>(data_), size_);
        if (fd_ >= 0) ::close(fd_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const char* data() const { return data_; }
    std::size_t size() const { return size_; }
    bool empty() const { return empty_; }
    bool regular() const { return regular_; }

private:
    int fd_ = -1;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool empty_ = false;
    bool regular_ = false;
};

}  // namespace celray
