// Smoothed differentiation of a sampled signal by local polynomial least squares (Savitzky-Golay
// for uniform samples): at each sample a polynomial of `order` is fitted to the valid samples
// within `half_window` samples on either side (the window is shifted inward at the ends so it stays
// full) and evaluated there, giving the smoothed value and its time derivative. Missing samples are
// left out of the fits, not filled in.
#pragma once

#include <vector>

namespace sideswipe::render {

struct LocalFit {
  std::vector<double> value;       ///< Smoothed signal [signal units].
  std::vector<double> derivative;  ///< Its time derivative [signal units / s].
  std::vector<bool> valid;         ///< False where too few valid samples were in the window.
};

/// Local polynomial fit of `y` sampled at times `t_s` (strictly increasing), `valid` marking the
/// usable samples (empty: all). Throws core::InputError when the sizes differ, `half_window` < 1
/// or `order` is not in [1, 4].
LocalFit FitLocalPolynomial(const std::vector<double>& t_s, const std::vector<double>& y,
                            const std::vector<bool>& valid, int half_window, int order = 2);

}  // namespace sideswipe::render
