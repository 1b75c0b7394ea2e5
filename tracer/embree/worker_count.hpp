#pragma once
// How many threads the tracer's task arenas get.
#include <algorithm>
#include <memory>
#include <mutex>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

namespace celray {

namespace detail {

// TBB's default limit on threads is the CPU set's size (taskset, cgroups): an arena asking for more
// gets no more threads, only TBB's "TBB Warning: The number of workers is currently limited ...".
// A request for N threads raises that limit to N for the rest of the process, so `--threads 4`
// pinned to one core still runs four workers: what a determinism check under taskset exercises is
// the tile order of four workers, not the cores. A host program's own, lower global_control still
// wins (TBB takes the lowest active limit).
inline void allowThreads(int threads) {
    static std::mutex mutex;
    static tbb::global_control* raised = nullptr;  // kept for the process: arenas come and go
    static int raisedTo = 0;
    const std::lock_guard<std::mutex> lock(mutex);
    if (threads <= raisedTo || threads <= tbb::this_task_arena::max_concurrency()) return;
    delete raised;  // before its successor: TBB would take the lower of the two
    raised = new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    raisedTo = threads;
}

}  // namespace detail

// `requested` threads, whatever the CPU set allows (0: TBB's default, every core of the set), but
// never more than a host's global_control lets run at once. The image does not depend on the count.
inline int arenaConcurrency(int requested) {
    if (requested > 0) detail::allowThreads(requested);
    const int limit = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    const int all = tbb::this_task_arena::max_concurrency();
    return requested > 0 ? std::max(1, std::min(requested, std::max(limit, 1))) : all;
}

}  // namespace celray
