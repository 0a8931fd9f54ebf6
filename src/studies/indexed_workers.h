// Runs n independent tasks on worker threads that take task indices from a shared counter and
// write into their own slot, so results do not depend on the thread count (reconstruction.h,
// posterior.h, calibration.h). The first exception stops the others and is rethrown.
#pragma once

#include <functional>

#include "core/trajectory.h"

namespace sideswipe::studies {

/// Calls task(i, scratch) for i in [0, n) on `threads` threads (each with its own scratch
/// trajectory; on the calling thread when threads is 1 and there is no progress). `progress`, when
/// set, is called on the calling thread about every 0.1 s with (tasks done, n) and once at the end.
void RunIndexed(int n, int threads, const std::function<void(int, core::Trajectory&)>& task,
                const std::function<void(int, int)>& progress);

}  // namespace sideswipe::studies
