#pragma once
// The process's resident memory as Linux reports it in /proc/self/status, and a reset of its
// high-water mark so each bench case measures its own peak.
#include <cstddef>

namespace celray::bench {

struct MemorySample {
    std::size_t residentBytes = 0;  // VmRSS
    std::size_t peakBytes = 0;      // VmHWM: the most resident since start or the last reset
};

MemorySample sampleMemory();

// Hands freed heap memory back to the system and restarts the high-water mark at the current
// resident size (/proc/self/clear_refs). Returns false where the kernel refuses the reset; the peak
// then covers the whole run so far.
bool resetPeakMemory();

}  // namespace celray::bench
