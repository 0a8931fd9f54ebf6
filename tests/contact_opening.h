// Shared test helper: where a run's contact first opens, read from its samples (the effects tests
// of the planar and the 3-D model compare it with the hysteresis law's permanent set).
#pragma once

#include "core/trajectory.h"

namespace sideswipe::testing {

/// Overlap of the last active sample before the contact first opens [m]; -1 when it never opens.
inline double OverlapWhereContactOpens_m(const core::Trajectory& t) {
  for (std::size_t i = 1; i < t.samples.size(); ++i) {
    if (t.samples[i - 1].contact.state != core::ContactState::kOpen &&
        t.samples[i].contact.state == core::ContactState::kOpen) {
      return t.samples[i - 1].contact.overlap_m;
    }
  }
  return -1.0;
}

}  // namespace sideswipe::testing
