#pragma once
// An allocator whose containers default-initialise their elements instead of value-initialising
// them: a std::vector of a trivial type resized with it leaves the new elements unwritten. For
// per-pixel planes that a render writes in full anyway, where filling them first would be a
// second, serial pass over megabytes of fresh pages.
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace celray {

template <class T, class Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
    using Traits = std::allocator_traits<Base>;

public:
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
    };
    using Base::Base;
    DefaultInitAllocator() = default;
    template <class U, class B>
    DefaultInitAllocator(const DefaultInitAllocator<U, B>& other) noexcept : Base(other) {}

    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
        ::new (static_cast<void*>(p)) U;  // default-initialised: nothing written for a trivial U
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
    }
};

}  // namespace celray
