// The damage scan and its density (see speed_scan.h).
#include "studies/speed_scan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sideswipe::studies {
namespace {

/// Share of the damage change across an interval by which its damage may bulge beyond the range
/// of its ends' (a parabola through both ends with its vertex 0.41 of the way in bulges that far;
/// half of it missed the crest of a sine between two points 1 rad apart) [-].
constexpr double kBulgeShare = 1.0;

/// The recursive halving of one interval [a, b]: appends the points strictly inside it, in order.
class Refiner {
 public:
  Refiner(const std::function<double(double)>& damage_m, double target_m,
          const SpeedScanSettings& s, int runs)
      : damage_m_(damage_m), target_m_(target_m), s_(s), runs_(runs) {}

  void Inside(const ScanPoint& a, const ScanPoint& b, std::vector<ScanPoint>& out) {
    const double change_m = std::abs(b.damage_m - a.damage_m);
    const double margin_m = s_.reach_m + kBulgeShare * change_m;
    const bool reachable = target_m_ >= std::min(a.damage_m, b.damage_m) - margin_m &&
                           target_m_ <= std::max(a.damage_m, b.damage_m) + margin_m;
    const bool wide = b.speed_mps - a.speed_mps >= 2.0 * s_.min_step_mps;
    if (!(change_m > s_.refine_m) || !reachable || !wide || runs_ >= s_.max_points) return;
    ScanPoint m;
    m.speed_mps = 0.5 * (a.speed_mps + b.speed_mps);
    m.damage_m = damage_m_(m.speed_mps);
    ++runs_;
    Inside(a, m, out);
    out.push_back(m);
    Inside(m, b, out);
  }

 private:
  const std::function<double(double)>& damage_m_;
  double target_m_;
  const SpeedScanSettings& s_;
  int runs_;
};

}  // namespace

void SpeedScanSettings::Validate() const {
  if (intervals < 1 || !(min_step_mps > 0.0) || !(refine_m > 0.0) || !(reach_m >= 0.0) ||
      max_points < intervals + 1) {
    throw std::invalid_argument(
        "SpeedScanSettings: need at least one interval, minimum step and refinement threshold > "
        "0, a reach >= 0 and room for the grid's points");
  }
}

std::vector<ScanPoint> ScanDamage(const std::function<double(double)>& damage_m, double lo_mps,
                                  double hi_mps, double target_m, const SpeedScanSettings& s) {
  s.Validate();
  if (!(hi_mps > lo_mps)) throw std::invalid_argument("ScanDamage: need lo < hi");
  const int intervals = s.intervals;
  std::vector<ScanPoint> grid(static_cast<std::size_t>(intervals) + 1);
  for (int i = 0; i <= intervals; ++i) {
    ScanPoint& p = grid[static_cast<std::size_t>(i)];
    p.speed_mps = i == intervals ? hi_mps : lo_mps + (hi_mps - lo_mps) * i / intervals;
    p.damage_m = damage_m(p.speed_mps);
  }
  Refiner refiner(damage_m, target_m, s, intervals + 1);
  std::vector<ScanPoint> out = {grid.front()};
  for (std::size_t i = 1; i < grid.size(); ++i) {
    refiner.Inside(grid[i - 1], grid[i], out);
    out.push_back(grid[i]);
  }
  return out;
}

ScanDensity::ScanDensity(std::vector<double> speeds_mps, std::vector<double> values)
    : v_(std::move(speeds_mps)), f_(std::move(values)) {
  if (v_.size() < 2 || v_.size() != f_.size()) {
    throw std::invalid_argument("ScanDensity: need at least two speeds and one value each");
  }
  cumulative_.assign(v_.size(), 0.0);
  for (std::size_t i = 1; i < v_.size(); ++i) {
    if (!(v_[i] > v_[i - 1]) || !(f_[i] >= 0.0) || !std::isfinite(f_[i]) || !(f_[0] >= 0.0)) {
      throw std::invalid_argument("ScanDensity: speeds must rise and values be finite, >= 0");
    }
    cumulative_[i] = cumulative_[i - 1] + 0.5 * (f_[i] + f_[i - 1]) * (v_[i] - v_[i - 1]);
  }
}

double ScanDensity::At(double v_mps) const {
  if (!(v_mps >= v_.front() && v_mps <= v_.back())) return 0.0;
  const auto it = std::upper_bound(v_.begin(), v_.end(), v_mps);
  const std::size_t i = it == v_.end() ? v_.size() - 1 : static_cast<std::size_t>(it - v_.begin());
  const std::size_t a = i - 1;
  const double t = (v_mps - v_[a]) / (v_[i] - v_[a]);
  return f_[a] + t * (f_[i] - f_[a]);
}

double ScanDensity::Draw(double u) const {
  const double total = Integral();
  if (!(total > 0.0)) throw std::invalid_argument("ScanDensity::Draw: the integral is zero");
  const double mass = std::clamp(u, 0.0, 1.0) * total;
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), mass);
  if (it == cumulative_.end()) return v_.back();
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());
  const std::size_t a = i - 1;
  const double h = v_[i] - v_[a];
  const double m = mass - cumulative_[a];
  // Share t of the interval where h (fa t + (fb - fa) t^2 / 2) = m, in the form without
  // cancellation: t = 2 m / (h (fa + sqrt(fa^2 + 2 (fb - fa) m / h))).
  const double fa = f_[a], fb = f_[i];
  const double root = std::sqrt(std::max(0.0, fa * fa + 2.0 * (fb - fa) * m / h));
  const double denominator = h * (fa + root);
  const double t = denominator > 0.0 ? std::clamp(2.0 * m / denominator, 0.0, 1.0) : 0.5;
  return v_[a] + t * h;
}

}  // namespace sideswipe::studies
