#pragma once
// Private to toon/mesh: large arrays backed by transparent huge pages where the kernel offers them
// on request (Debian's default "madvise" mode). Filling a fresh 100 MB array otherwise takes one
// page fault per 4 KiB, and on a virtual machine those faults cost more than reading the mesh
// file: measured, they were a quarter of a 1M-triangle load.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <sys/mman.h>

namespace celray {

// Asks for huge pages on the 2 MiB-aligned part of [data, data + bytes) not yet touched; a hint
// only (nothing happens where the kernel does not offer them).
inline void adviseHugePages(const void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    if (bytes < 2 * kHuge) return;
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// v.resize(n) for a vector still empty, its storage advised before the fill touches it.
template <typename T>
void resizeOnHugePages(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), n * sizeof(T));
    v.resize(n);
}

}  // namespace celray
