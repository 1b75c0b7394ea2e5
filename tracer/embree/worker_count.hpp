#pragma once
// How many threads the tracer's task arenas get.
#include <algorithm>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

namespace celray {

// `requested` threads (0: TBB's default, every core), but never more than TBB lets run at once:
// an arena asking for more gets no more threads, only TBB's "TBB Warning: The number of workers is
// currently limited ..." on stderr. Since the image does not depend on the count, asking for more
// threads than cores is allowed and quietly means all of them.
inline int arenaConcurrency(int requested) {
    const int limit = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    const int all = tbb::this_task_arena::max_concurrency();
    return requested > 0 ? std::max(1, std::min(requested, std::max(limit, 1))) : all;
}

}  // namespace celray
