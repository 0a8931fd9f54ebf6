// Floors of the series' mean absolute errors under speed scaling: see series_limits.h.
#include "diagnose/series_limits.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

namespace sideswipe::diagnose {
namespace {

/// Per test of a pair: the measured value and the basis it would be proportional to.
struct Point {
  double measured = 0.0;
  double basis = 1.0;
};

const SeriesQuantityRow* Row(const SeriesTestResult& t, const std::string& q) {
  for (const SeriesQuantityRow& row : t.rows) {
    if (row.quantity.name == q) return &row;
  }
  return nullptr;
}

/// Sum over the points of loss(c * basis, measured), at the best c of the pair; the optimum of a
/// sum of absolute (or absolute log) errors lies where one point is met exactly, so those c are
/// the candidates. `c_max` caps c (the momentum bound: no more than the whole bound).
double BestSum(const std::vector<Point>& points, double c_max,
               const std::function<double(double, double)>& loss) {
  double best = std::numeric_limits<double>::infinity();
  for (const Point& p : points) {
    const double c = std::min(c_max, p.measured / p.basis);
    double sum = 0.0;
    for (const Point& q : points) sum += loss(c * q.basis, q.measured);
    best = std::min(best, sum);
  }
  return best;
}

double RelAbs(double model, double measured) { return std::abs(model - measured) / measured; }
double LogAbs(double model, double measured) { return std::abs(std::log(model / measured)); }

}  // namespace

std::vector<SeriesLimit> ScalingLimits(const std::vector<SeriesTestResult>& tests) {
  struct Spec {
    std::string quantity;
    std::string model;
    double c_max;
    std::function<bool(const SeriesTestResult&, Point&)> point;
    std::function<double(double, double)> loss;
  };
  auto value = [](const SeriesTestResult& t, const std::string& q, double& out) {
    const SeriesQuantityRow* row = Row(t, q);
    if (!row || !(std::abs(row->quantity.measured) > 0.0)) return false;
    out = std::abs(row->quantity.measured);
    return true;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Spec> specs = {
      {"peak_ax", "proportional to the nominal closing speed, one constant per bumper pair", inf,
       [&](const SeriesTestResult& t, Point& p) {
         p.basis = t.speed_nominal_kph;
         return value(t, "peak_ax", p.measured);
       },
       RelAbs},
      {"delta_v",
       "a share (at most all) of the momentum bound at the nominal speed, one share per bumper "
       "pair",
       1.0,
       [&](const SeriesTestResult& t, Point& p) {
         p.basis = t.bound_nominal_mps;
         return p.basis > 0.0 && value(t, "delta_v", p.measured);
       },
       RelAbs},
      {"duration", "one duration per bumper pair, whatever the speed", inf,
       [&](const SeriesTestResult& t, Point& p) {
         p.basis = 1.0;
         return value(t, "duration", p.measured);
       },
       RelAbs},
      // a_x and delta-V both proportional to the speed: their ratio is one constant per pair
      // whatever the speeds are, so |e_ax| + |e_dV| >= |ln(ratio / constant)| to first order.
      {"peak_ax+delta_v",
       "peak a_x over delta-V one constant per bumper pair, whatever the speeds (the floor is "
       "for the sum of the two mean absolute errors)",
       inf,
       [&](const SeriesTestResult& t, Point& p) {
         double ax = 0.0, dv = 0.0;
         if (!value(t, "peak_ax", ax) || !value(t, "delta_v", dv)) return false;
         p.measured = ax / dv;
         p.basis = 1.0;
         return true;
       },
       LogAbs},
  };
  std::vector<SeriesLimit> out;
  // The momentum bound alone: a measured delta-V above its bound at the nominal speed is an
  // error no force between the cars can remove, whatever else the model does.
  double above = 0.0;
  int n_bound = 0;
  for (const SeriesTestResult& t : tests) {
    double dv = 0.0;
    if (!(t.bound_nominal_mps > 0.0) || !value(t, "delta_v", dv)) continue;
    above += std::max(0.0, dv - t.bound_nominal_mps) / dv;
    ++n_bound;
  }
  if (n_bound > 0) {
    out.push_back({"delta_v (bound)",
                   "any model at the nominal speeds: the part above the momentum bound",
                   above / n_bound});
  }
  for (const Spec& spec : specs) {
    std::map<std::string, std::vector<Point>> by_pair;
    int n = 0;
    for (const SeriesTestResult& t : tests) {
      Point p;
      if (!spec.point(t, p)) continue;
      by_pair[t.pair].push_back(p);
      ++n;
    }
    if (n == 0) continue;
    double sum = 0.0;
    for (const auto& entry : by_pair) sum += BestSum(entry.second, spec.c_max, spec.loss);
    out.push_back({spec.quantity, spec.model, sum / n});
  }
  return out;
}

}  // namespace sideswipe::diagnose
