#include <celray/plane_allocator.hpp>

#include <mutex>

namespace celray::plane_storage {

namespace {

// Smaller planes come and go in the allocator's own free lists; only a plane of pages is worth keeping.
constexpr std::size_t kKeptAtLeast = std::size_t(1) << 20;

struct KeptBlock {
    std::mutex mutex;
    void* block = nullptr;
    std::size_t bytes = 0;
};

KeptBlock& kept() {
    static KeptBlock* one = new KeptBlock;  // never destroyed: planes may be freed during exit
    return *one;
}

}  // namespace

void* take(std::size_t bytes) {
    if (bytes >= kKeptAtLeast) {
        KeptBlock& k = kept();
        std::lock_guard<std::mutex> lock(k.mutex);
        if (k.block && k.bytes == bytes) {
            void* block = k.block;
            k.block = nullptr;
            k.bytes = 0;
            return block;
        }
    }
    return ::operator new(bytes);
}

void give(void* block, std::size_t bytes) noexcept {
    if (!block) return;
    if (bytes < kKeptAtLeast) {
        ::operator delete(block);
        return;
    }
    void* old = nullptr;
    {
        KeptBlock& k = kept();
        std::lock_guard<std::mutex> lock(k.mutex);
        old = k.block;
        k.block = block;
        k.bytes = bytes;
    }
    ::operator delete(old);  // after the lock is released
}

}  // namespace celray::plane_storage
