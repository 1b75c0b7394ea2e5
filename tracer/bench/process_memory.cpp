#include "tracer/bench/process_memory.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <malloc.h>

namespace celray::bench {

namespace {
// "VmRSS:     12345 kB" -> bytes.
std::size_t kilobytesField(const std::string& line) {
    std::size_t value = 0;
    for (char c : line)
        if (c >= '0' && c <= '9') value = value * 10 + std::size_t(c - '0');
    return value * 1024;
}
}  // namespace

MemorySample sampleMemory() {
    MemorySample sample;
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) == 0) sample.residentBytes = kilobytesField(line);
        if (line.rfind("VmHWM:", 0) == 0) sample.peakBytes = kilobytesField(line);
    }
    return sample;
}

bool resetPeakMemory() {
    ::malloc_trim(0);
    // Writing 5 resets the peak resident set size (Linux 4.0 and later).
    std::FILE* refs = std::fopen("/proc/self/clear_refs", "w");
    if (!refs) return false;
    const bool ok = std::fputs("5", refs) >= 0;
    return std::fclose(refs) == 0 && ok;
}

}  // namespace celray::bench
