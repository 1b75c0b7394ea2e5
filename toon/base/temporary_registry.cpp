#include "toon/base/temporary_registry.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace celray {

namespace fs = std::filesystem;

namespace {

// Fixed slots of characters, each published by a lock-free flag once its path is complete. Sixteen:
// a comparison writes four images at once into a folder of six files.
constexpr int kSlots = 16;
constexpr std::size_t kSlotPathSize = 4096;
char slotPaths[kSlots][kSlotPathSize];
RegisteredTemporary::Kind slotKind[kSlots];
std::atomic<bool> slotClaimed[kSlots];
std::atomic<bool> slotPublished[kSlots];
static_assert(std::atomic<bool>::is_always_lock_free, "signal handlers need lock-free flags");

bool processIsGone(const std::string& digits) {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    const long pid = std::stol(digits);
    if (pid <= 1 || pid == long(::getpid())) return false;
    // EPERM: it exists and belongs to someone else, so it may still be writing.
    return ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
}

// The folder, its files and its empty subfolders, with system calls only (open, getdents64,
// unlinkat, rmdir: no allocation, no lock), so a signal handler may call it. The listing is read
// again from the start after each pass that removed something, since removing entries while
// reading may skip some; a file that appears meanwhile (a child still writing) gets a few passes.
void removeFlatFolderNow(const char* path) {
    const int folder = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder < 0) return;
    alignas(8) char buffer[4096];
    for (int pass = 0; pass < 8; ++pass) {
        bool removed = false;
        ::lseek(folder, 0, SEEK_SET);
        for (;;) {
            const long n = ::syscall(SYS_getdents64, folder, buffer, sizeof buffer);
            if (n <= 0) break;
            for (long offset = 0; offset < n;) {
                // struct linux_dirent64: ino (8), off (8), reclen (2), type (1), name.
                unsigned short length = 0;
                std::memcpy(&length, buffer + offset + 16, sizeof length);
                const char* name = buffer + offset + 19;
                if (length == 0) break;
                offset += length;
                if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
                if (::unlinkat(folder, name, 0) == 0 || ::unlinkat(folder, name, AT_REMOVEDIR) == 0) removed = true;
            }
        }
        if (::rmdir(path) == 0 || !removed) break;
    }
    ::close(folder);
}

}  // namespace

RegisteredTemporary::RegisteredTemporary(const std::string& path, Kind kind) {
    if (path.size() >= kSlotPathSize) return;
    for (int i = 0; i < kSlots; ++i) {
        if (slotClaimed[i].exchange(true)) continue;
        std::memcpy(slotPaths[i], path.c_str(), path.size() + 1);
        slotKind[i] = kind;
        slotPublished[i].store(true);
        slot_ = i;
        return;
    }
}

RegisteredTemporary::~RegisteredTemporary() {
    if (slot_ < 0) return;
    slotPublished[slot_].store(false);
    slotClaimed[slot_].store(false);
}

void removeTemporaryFilesNow() {
    using Kind = RegisteredTemporary::Kind;
    for (int i = 0; i < kSlots; ++i)
        if (slotPublished[i].load() && slotKind[i] == Kind::File) ::unlink(slotPaths[i]);
    for (int i = 0; i < kSlots; ++i)
        if (slotPublished[i].load() && slotKind[i] == Kind::ScratchFolder) removeFlatFolderNow(slotPaths[i]);
    for (int i = 0; i < kSlots; ++i)
        if (slotPublished[i].load() && slotKind[i] == Kind::Folder) ::rmdir(slotPaths[i]);
}

void removeStaleTemporaries(const std::string& folder, const std::string& prefix, const std::string& suffix) {
    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? fs::path(".") : fs::path(folder), ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        if (!processIsGone(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()))) continue;
        std::error_code ignored;  // best effort: a stale file that cannot be removed harms nothing new
        fs::remove_all(it->path(), ignored);
    }
}

}  // namespace celray
