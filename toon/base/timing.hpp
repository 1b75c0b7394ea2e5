#pragma once
// Stage timing: every figure celray prints comes from the steady clock through this one helper.
#include <chrono>

namespace celray {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace celray
