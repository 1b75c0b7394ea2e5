#pragma once
// Per-pixel planes (a render's framebuffer, its passes) allocated with transparent huge pages. A
// 1080p plane is megabytes of fresh pages; faulting them in 2 MiB pieces instead of 4 KiB ones
// costs a fraction of the time (the first touch of new memory is dear on virtual machines).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <type_traits>
#include <vector>

#include <sys/mman.h>

#include <tbb/parallel_for.h>

namespace celray {

// Makes v empty with room for n elements in fresh memory advised for huge pages.
template <class T, class Allocator>
void reserveFreshPlane(std::vector<T, Allocator>& v, std::size_t n) {
    v = std::vector<T, Allocator>();
    v.reserve(n);
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + n * sizeof(T);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // advice only
#endif
}

// Faults in the pages of [data, data + bytes) on the calling task arena's threads, a huge page
// at a time, without writing them (MADV_POPULATE_WRITE, Linux 5.14): on a virtual machine the
// first touch of a fresh 1080p colour plane costs more than writing it, and the zeroing below
// would pay it on one thread. Advice only: elsewhere the zeroing faults them in as before.
inline void populateInParallel(void* data, std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
    constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21, kPage = 4096;
    if (bytes < 2 * kHuge) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
    if (end <= begin) return;
    const std::uintptr_t firstHuge = begin / kHuge, lastHuge = (end - 1) / kHuge;
    tbb::parallel_for(firstHuge, lastHuge + 1, [&](std::uintptr_t h) {
        const std::uintptr_t from = std::max(begin, h * kHuge), to = std::min(end, (h + 1) * kHuge);
        ::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
    });
#else
    (void)data, (void)bytes;
#endif
}

// Makes v hold n copies of `fill` in fresh memory advised for huge pages; keeps the existing
// storage when it already has exactly n elements (only refilled then).
template <class T>
void allocatePlane(std::vector<T>& v, std::size_t n, const T& fill) {
    if (v.size() == n) {
        std::fill(v.begin(), v.end(), fill);
        return;
    }
    reserveFreshPlane(v, n);
    v.resize(n, fill);
}

// The same with zeroed elements. A std::vector value-initialises them, which the standard library
// zeroes in one vectorised pass; a plane whose allocator does not (celray::ColorPlane) is zeroed here.
// Copying a fill value element by element took eight times as long for a 1080p colour plane
// (8.7 ms against 1.0 ms of one thread's time, each frame, before any tile ran).
template <class T, class Allocator>
void allocatePlane(std::vector<T, Allocator>& v, std::size_t n) {
    constexpr bool valueInitialises = std::is_same_v<Allocator, std::allocator<T>>;
    if (v.size() != n) {
        reserveFreshPlane(v, n);
        populateInParallel(v.data(), n * sizeof(T));
        v.resize(n);
        if (valueInitialises) return;
    }
    if constexpr (std::is_trivial_v<T>)
        std::memset(static_cast<void*>(v.data()), 0, n * sizeof(T));
    else
        std::fill(v.begin(), v.end(), T());
}

// The same for a plane its user writes in full before reading it (a DefaultInitAllocator vector
// of a trivial type): the n elements are left unwritten, so the pages are first touched by the
// parallel loop that fills them rather than by a serial fill beforehand.
template <class T, class Allocator>
void allocateUnfilledPlane(std::vector<T, Allocator>& v, std::size_t n) {
    if (v.size() == n) return;
    reserveFreshPlane(v, n);
    v.resize(n);
}

// allocatePlane for several planes at once, side by side on the calling task arena's threads: a
// fresh plane costs mostly its page faults and the zeroing of its pages, which then run in parallel.
template <class T>
void allocatePlanes(const std::vector<std::vector<T>*>& planes, std::size_t n, const T& fill) {
    tbb::parallel_for(std::size_t(0), planes.size(), [&](std::size_t i) { allocatePlane(*planes[i], n, fill); });
}
template <class T>
void allocatePlanes(std::initializer_list<std::vector<T>*> planes, std::size_t n, const T& fill) {
    allocatePlanes(std::vector<std::vector<T>*>(planes), n, fill);
}
template <class T>
void allocatePlanes(const std::vector<std::vector<T>*>& planes, std::size_t n) {
    tbb::parallel_for(std::size_t(0), planes.size(), [&](std::size_t i) { allocatePlane(*planes[i], n); });
}
template <class T>
void allocatePlanes(std::initializer_list<std::vector<T>*> planes, std::size_t n) {
    allocatePlanes(std::vector<std::vector<T>*>(planes), n);
}

}  // namespace celray
