// Normal force-deflection laws of the lumped lateral contact stiffness (paper eq. 1: F = k*d; eq.
// 9: a quadratic fit; the paper: "any force-deflection model, such as a system of nonlinear springs
// and dashpots, or even an arbitrary function"). The same objects serve the planar model and the
// Bullet scene's contact callback. A law returns the force it would apply; the contact, not the
// law, clamps it at zero (no adhesion) and opens when it reaches zero.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::analytic {

class ForceLaw {
 public:
  virtual ~ForceLaw() = default;
  /// Unclamped normal force [N] at overlap `overlap_m` (>= 0) [m], growing at `overlap_rate_mps`.
  virtual double Force_N(double overlap_m, double overlap_rate_mps) const = 0;
  /// Short description with parameters, for reports.
  virtual std::string Describe() const = 0;
};

/// F = k*d (paper eq. 1).
class LinearSpringLaw final : public ForceLaw {
 public:
  explicit LinearSpringLaw(double stiffness_N_per_m) : k_N_per_m_(stiffness_N_per_m) {}
  double Force_N(double overlap_m, double) const override { return k_N_per_m_ * overlap_m; }
  std::string Describe() const override;

 private:
  double k_N_per_m_;  ///< [N/m]
};

/// F = k1*d + k2*d^2 (the shape of paper eq. 9).
class QuadraticSpringLaw final : public ForceLaw {
 public:
  QuadraticSpringLaw(double k1_N_per_m, double k2_N_per_m2) : k1_(k1_N_per_m), k2_(k2_N_per_m2) {}
  double Force_N(double overlap_m, double) const override {
    return overlap_m * (k1_ + k2_ * overlap_m);
  }
  std::string Describe() const override;

 private:
  double k1_;  ///< [N/m]
  double k2_;  ///< [N/m^2]
};

/// F = k*d + c*dd/dt (spec/measured-data.md `contact_damping`): may fall to zero while d > 0,
/// which opens the contact.
class SpringDashpotLaw final : public ForceLaw {
 public:
  SpringDashpotLaw(double k_N_per_m, double c_N_s_per_m) : k_(k_N_per_m), c_(c_N_s_per_m) {}
  double Force_N(double overlap_m, double overlap_rate_mps) const override {
    return k_ * overlap_m + c_ * overlap_rate_mps;
  }
  std::string Describe() const override;

 private:
  double k_;  ///< [N/m]
  double c_;  ///< [N s/m]
};

/// Piecewise-linear through (deflection, force) points sorted by deflection, starting at d = 0;
/// beyond the last point it continues along the last segment.
class TabulatedLaw final : public ForceLaw {
 public:
  explicit TabulatedLaw(std::vector<std::pair<double, double>> points_m_N);
  double Force_N(double overlap_m, double) const override;
  std::string Describe() const override;

 private:
  std::vector<std::pair<double, double>> points_m_N_;
};

/// Builds the law a scenario names. Throws core::InputError on an unusable table.
std::unique_ptr<ForceLaw> MakeForceLaw(const core::ForceLawSpec& spec);

}  // namespace sideswipe::analytic
