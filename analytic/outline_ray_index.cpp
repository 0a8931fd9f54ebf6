// A point's place among an outline's rays, by angle or by edge: see outline_ray_index.h.
#include "analytic/outline_ray_index.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sideswipe::analytic {
namespace {

/// A point this close to the half-way direction (relative to its bracket's tau span) leaves the
/// nearest ray open [-].
constexpr double kHalfMargin = 1e-9;
/// Rays closer than this cosine to parallel with an edge's line are not indexed on it (their
/// crossing would lie about 50 d_k away) [-].
constexpr double kMinFacing = 0.02;

int Wrap(int j, int count) { return ((j % count) + count) % count; }

}  // namespace

RayPosition RayPositionByAngle(double x_m, double y_m, int count) {
  double f = std::atan2(y_m, x_m) / (2.0 * std::numbers::pi) * count;
  if (f < 0.0) f += count;
  int j = static_cast<int>(std::floor(f));
  const double w = f - j;
  j %= count;
  return {j, (j + 1) % count, w};
}

EdgeRayIndex::EdgeRayIndex(const std::vector<std::array<double, 2>>& polygon_m,
                           const std::vector<std::array<double, 2>>& normal,
                           const std::vector<double>& offset_m, int count) {
  const std::size_t n = std::min(polygon_m.size(), std::min(normal.size(), offset_m.size()));
  edges_.resize(normal.size());
  if (count < 3) return;
  const double spacing_rad = 2.0 * std::numbers::pi / count;
  per_rad_ = count / (2.0 * std::numbers::pi);
  if (spacing_rad > kMaxSpacing_rad) return;
  for (std::size_t k = 0; k < n; ++k) {
    Edge& e = edges_[k];
    const double nx = normal[k][0], ny = normal[k][1], d = offset_m[k];
    if (!(d > 0.0)) continue;
    const double tx = -ny, ty = nx;
    // tau of the crossing with the line of ray j's direction (as MakeOutlineRays builds it), or
    // of the direction half-way to ray j + 1.
    auto tau_at = [&](double angle, double& tau) {
      const double ux = std::cos(angle), uy = std::sin(angle);
      const double facing = nx * ux + ny * uy;
      if (!(facing > kMinFacing)) return false;
      tau = d * (tx * ux + ty * uy) / facing;
      return true;
    };
    auto tau_of = [&](int j, double& tau) {
      return tau_at(2.0 * std::numbers::pi * Wrap(j, count) / count, tau);
    };
    const std::array<double, 2>& v0 = polygon_m[k];
    const std::array<double, 2>& v1 = polygon_m[(k + 1) % polygon_m.size()];
    const double tau_a = tx * v0[0] + ty * v0[1], tau_b = tx * v1[0] + ty * v1[1];
    const double tau_min = std::min(tau_a, tau_b), tau_max = std::max(tau_a, tau_b);
    // From the ray nearest the normal: the last ray at or before the edge's start, then every
    // ray up to the first at or beyond its end (unwrapped indices, angle growing with tau).
    int lo = static_cast<int>(std::floor(std::atan2(ny, nx) / spacing_rad));
    double tau = 0.0;
    bool ok = tau_of(lo, tau);
    for (int guard = 0; ok && tau > tau_min && guard < count; ++guard) ok = tau_of(--lo, tau);
    for (double next = 0.0; ok && tau_of(lo + 1, next) && next <= tau_min; tau = next) ++lo;
    if (!ok) continue;
    std::vector<int> ray = {Wrap(lo, count)};
    std::vector<double> taus = {tau};
    for (int j = lo + 1; ok && taus.back() < tau_max && j < lo + count; ++j) {
      ok = tau_of(j, tau) && tau > taus.back();
      ray.push_back(Wrap(j, count));
      taus.push_back(tau);
    }
    if (!ok || taus.size() < 2 || taus.back() < tau_max) continue;
    double spacing_m = taus[1] - taus[0];
    for (std::size_t i = 1; i + 1 < taus.size(); ++i) {
      spacing_m = std::min(spacing_m, taus[i + 1] - taus[i]);
    }
    const double span_cells = (taus.back() - taus.front()) / spacing_m;
    if (!(spacing_m > 0.0) || !(span_cells < static_cast<double>(kMaxCells))) continue;
    const std::size_t cells = static_cast<std::size_t>(span_cells) + 1;
    e.cell_first.resize(cells);
    for (std::size_t c = 0, i = 0; c < cells; ++c) {
      const double start_m = taus.front() + static_cast<double>(c) * spacing_m;
      while (i + 1 < taus.size() && taus[i + 1] <= start_m) ++i;
      e.cell_first[c] = static_cast<int>(i);
    }
    e.half_m.resize(taus.size() - 1);
    for (std::size_t i = 0; i + 1 < taus.size(); ++i) {
      ok = ok && tau_at(2.0 * std::numbers::pi * (lo + static_cast<double>(i) + 0.5) / count,
                        e.half_m[i]);
    }
    if (!ok) continue;
    e.d_m = d;
    e.d2_m2 = d * d;
    e.ray = std::move(ray);
    e.tau_m = std::move(taus);
    e.tau0_m = e.tau_m.front();
    e.cells_per_m = 1.0 / spacing_m;
    e.usable = true;
  }
}

int EdgeRayIndex::EntryOf(const Edge& e, double tau_m) {
  const double cell = (tau_m - e.tau0_m) * e.cells_per_m;
  if (!(cell >= 0.0)) return -1;  // before the first ray (or not a number)
  const std::size_t c =
      std::min(static_cast<std::size_t>(std::min(cell, 1e9)), e.cell_first.size() - 1);
  const int last = static_cast<int>(e.tau_m.size()) - 1;
  int i = e.cell_first[c];
  while (i > 0 && e.tau_m[i] > tau_m) --i;
  while (i < last && e.tau_m[i + 1] <= tau_m) ++i;
  if (i >= last || e.tau_m[i] > tau_m) return -1;  // beyond the last ray
  return i;
}

bool EdgeRayIndex::Bracket(std::size_t edge, double tau_m, RayBracket& out) const {
  if (edge >= edges_.size() || !edges_[edge].usable) return false;
  const Edge& e = edges_[edge];
  const int i = EntryOf(e, tau_m);
  if (i < 0) return false;
  out.ray = e.ray[i];
  out.next = e.ray[i + 1];
  const double from_half_m = tau_m - e.half_m[i];
  const double margin_m = kHalfMargin * (e.tau_m[i + 1] - e.tau_m[i]);
  out.nearest = from_half_m < -margin_m ? out.ray : from_half_m > margin_m ? out.next : -1;
  return true;
}

bool EdgeRayIndex::Locate(std::size_t edge, double tau_m, RayPosition& out) const {
  if (edge >= edges_.size() || !edges_[edge].usable) return false;
  const Edge& e = edges_[edge];
  const int i = EntryOf(e, tau_m);
  if (i < 0) return false;
  const double tau_j = e.tau_m[i];
  const double z = e.d_m * (tau_m - tau_j) / (e.d2_m2 + tau_m * tau_j);
  const double z2 = z * z;
  // atan(z) = z - z^3/3 + z^5/5 - ... to z^13 (Horner).
  const double atan_z =
      z *
      (1.0 +
       z2 * (-1.0 / 3.0 +
             z2 * (1.0 / 5.0 +
                   z2 * (-1.0 / 7.0 + z2 * (1.0 / 9.0 + z2 * (-1.0 / 11.0 + z2 * (1.0 / 13.0)))))));
  out.ray = e.ray[i];
  out.next = e.ray[i + 1];
  out.weight = atan_z * per_rad_;
  return true;
}

}  // namespace sideswipe::analytic
