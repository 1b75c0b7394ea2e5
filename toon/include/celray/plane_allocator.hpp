#pragma once
// The allocator of celray's colour planes (Image::color). A render writes every pixel of its frame,
// so a resize leaves new pixels unwritten (Image(w, h) and copies still give defined values), and
// the storage of the last large plane freed is kept for the next plane of the same size: a host
// rendering frame after frame (a viewport, a sequence) then writes into resident pages, where a
// fresh 1080p plane cost the kernel's zeroing of 33 MB and its page faults, about 4 % of a frame.
#include <cstddef>
#include <new>
#include <type_traits>

namespace celray {

namespace plane_storage {
// Storage of `bytes` bytes: the kept block when it has that size, otherwise operator new's.
void* take(std::size_t bytes);
// Gives storage back: kept (in place of any block kept before) when it is large, else deleted.
void give(void* block, std::size_t bytes) noexcept;
}  // namespace plane_storage

template <class T>
class PlaneAllocator {
public:
    using value_type = T;
    PlaneAllocator() = default;
    template <class U>
    PlaneAllocator(const PlaneAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "planes hold plain values");
        return static_cast<T*>(plane_storage::take(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { plane_storage::give(p, n * sizeof(T)); }

    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
        ::new (static_cast<void*>(p)) U;  // default-initialised: nothing written for a trivial U
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
    }

    template <class U>
    bool operator==(const PlaneAllocator<U>&) const noexcept { return true; }
    template <class U>
    bool operator!=(const PlaneAllocator<U>&) const noexcept { return false; }
};

}  // namespace celray
