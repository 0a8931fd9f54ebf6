// Where a time falls among a trajectory's samples: the two samples around it and the linear
// interpolation weight between them. Shared by everything that reads a trajectory at arbitrary
// times (renderer, digitiser comparisons).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/trajectory.h"

namespace sideswipe::core {

struct SampleBracket {
  std::size_t i0 = 0;   ///< Sample at or before the time.
  std::size_t i1 = 0;   ///< Sample after it (equal to i0 at the ends).
  double weight = 0.0;  ///< Interpolation weight of i1, in [0, 1].
};

/// Brackets `t_s` in `samples` (sorted by time, not empty); times outside clamp to the ends.
inline SampleBracket BracketSample(const std::vector<Sample>& samples, double t_s) {
  const auto later = std::upper_bound(samples.begin(), samples.end(), t_s,
                                      [](double t, const Sample& s) { return t < s.t_s; });
  SampleBracket b;
  b.i1 =
      std::min<std::size_t>(static_cast<std::size_t>(later - samples.begin()), samples.size() - 1);
  b.i0 = b.i1 > 0 ? b.i1 - 1 : 0;
  const double span_s = samples[b.i1].t_s - samples[b.i0].t_s;
  b.weight = span_s > 0.0 ? std::clamp((t_s - samples[b.i0].t_s) / span_s, 0.0, 1.0) : 0.0;
  return b;
}

}  // namespace sideswipe::core
