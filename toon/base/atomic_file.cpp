#include "toon/base/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <celray/error.hpp>

namespace celray {

namespace fs = std::filesystem;

namespace {

// Temporaries being written, where a signal handler can find them without allocating or locking:
// fixed slots of characters, each published by a lock-free flag once its path is complete.
constexpr int kTemporarySlots = 8;
constexpr std::size_t kSlotPathSize = 4096;
char temporaryPaths[kTemporarySlots][kSlotPathSize];
std::atomic<bool> slotClaimed[kTemporarySlots];
std::atomic<bool> slotPublished[kTemporarySlots];
static_assert(std::atomic<bool>::is_always_lock_free, "signal handlers need lock-free flags");

// Registers a temporary for the length of a write. With every slot taken (more than eight
// concurrent writes) or an over-long path, the file is simply not registered.
class PendingTemporary {
public:
    explicit PendingTemporary(const std::string& path) {
        if (path.size() >= kSlotPathSize) return;
        for (int i = 0; i < kTemporarySlots; ++i) {
            if (slotClaimed[i].exchange(true)) continue;
            std::memcpy(temporaryPaths[i], path.c_str(), path.size() + 1);
            slotPublished[i].store(true);
            slot_ = i;
            return;
        }
    }
    ~PendingTemporary() {
        if (slot_ < 0) return;
        slotPublished[slot_].store(false);
        slotClaimed[slot_].store(false);
    }
    PendingTemporary(const PendingTemporary&) = delete;
    PendingTemporary& operator=(const PendingTemporary&) = delete;

private:
    int slot_ = -1;
};

}  // namespace

std::string temporaryPathFor(const std::string& target) {
    const fs::path path(target);
    const std::string name =
        "." + path.stem().string() + ".celray-tmp-" + std::to_string(::getpid()) + path.extension().string();
    return (path.parent_path() / name).string();
}

void writeAtomically(const std::string& target, const std::function<void(const std::string&)>& writeTo) {
    const std::string temporary = temporaryPathFor(target);
    const PendingTemporary pending(temporary);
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

void writeTextFile(const std::string& path, const std::string& text) {
    writeAtomically(path, [&](const std::string& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw fileError(path, std::string("cannot write (") + std::strerror(errno) + ")");
        out << text;
        out.close();
        if (!out) throw fileError(path, "write failed");
    });
}

void removeTemporaryFilesNow() {
    for (int i = 0; i < kTemporarySlots; ++i)
        if (slotPublished[i].load()) ::unlink(temporaryPaths[i]);
}

}  // namespace celray
