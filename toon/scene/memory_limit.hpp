#pragma once
// How much memory celray may use and how much an image takes, for the checks made before anything
// large is allocated (validateImageSettings, the trace's memory estimate) and their messages.
// Not public: a host program sets BuildOptions::memoryLimit and gets Error when a scene is too big.
#include <cstddef>
#include <string>

namespace celray {

// The memory this process may use: the least of the machine's memory, its address-space limit
// (ulimit -v) and its control group's limit (a container), with the name of the one that binds.
struct MemoryLimit {
    std::size_t bytes;
    std::string what;
};
MemoryLimit availableMemory();
std::string humanBytes(double bytes);  // "3.2 GiB", "512 MiB"

// Bytes the tracer's framebuffer and per-pixel records need for an image of this size.
std::size_t framebufferBytes(int width, int height);

}  // namespace celray
