// Local polynomial least squares (see local_polynomial.h). Each fit solves the (order+1)^2 normal
// equations in a time variable centred on the evaluated sample and scaled by the window length,
// which keeps them well conditioned.
#include "render/local_polynomial.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>

#include "core/errors.h"

namespace sideswipe::render {

LocalFit FitLocalPolynomial(const std::vector<double>& t_s, const std::vector<double>& y,
                            const std::vector<bool>& valid, int half_window, int order) {
  const int n = static_cast<int>(t_s.size());
  if (static_cast<int>(y.size()) != n || (!valid.empty() && static_cast<int>(valid.size()) != n)) {
    throw core::InputError("local polynomial fit: times, values and validity differ in length");
  }
  if (half_window < 1) {
    throw core::InputError("local polynomial half window", std::to_string(half_window), ">= 1");
  }
  if (order < 1 || order > 4) {
    throw core::InputError("local polynomial order", std::to_string(order), "1 to 4");
  }
  auto usable = [&valid](int i) { return valid.empty() || valid[i]; };
  LocalFit fit;
  fit.value.assign(n, 0.0);
  fit.derivative.assign(n, 0.0);
  fit.valid.assign(n, false);
  const int span = 2 * half_window + 1;
  for (int i = 0; i < n; ++i) {
    if (!usable(i)) continue;
    int lo = i - half_window;
    int hi = i + half_window;
    if (lo < 0) {
      lo = 0;
      hi = std::min(n - 1, span - 1);
    }
    if (hi > n - 1) {
      hi = n - 1;
      lo = std::max(0, n - span);
    }
    const double scale_s = std::max(t_s[hi] - t_s[lo], 1e-12);
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(order + 1, order + 1);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(order + 1);
    Eigen::VectorXd powers(order + 1);
    int count = 0;
    for (int j = lo; j <= hi; ++j) {
      if (!usable(j)) continue;
      const double tau = (t_s[j] - t_s[i]) / scale_s;
      powers(0) = 1.0;
      for (int k = 1; k <= order; ++k) powers(k) = powers(k - 1) * tau;
      normal += powers * powers.transpose();
      rhs += powers * y[j];
      ++count;
    }
    if (count < order + 2) continue;
    const Eigen::VectorXd c = normal.ldlt().solve(rhs);
    fit.value[i] = c(0);
    fit.derivative[i] = c(1) / scale_s;
    fit.valid[i] = true;
  }
  return fit;
}

}  // namespace sideswipe::render
