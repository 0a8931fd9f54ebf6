// Normal force of the spring contact with the workflow's contact effects (spec/measured-data.md
// "The effects"; the paper's Methods name "nonlinear springs and dashpots"):
//   elastic loading:   F_e(d) = k1*d + k2*d^2          (progressive_stiffness; k2 = 0: paper eq. 1)
//   contact_hysteresis: below the deepest overlap d_max the force follows the unloading line of
//     slope k_u = (k_u/k)*k1 from (d_max, F_e(d_max)), reaching zero at the permanent set
//     d_p = d_max - F_e(d_max)/k_u (= d_max*(1 - k/k_u) for the linear law); reloading follows the
//     same line up to d_max, then F_e again. d_max is memory, committed after each accepted step.
//   contact_damping:   F = F_e + c*dd/dt, from first contact on.
// The returned value is unclamped: the contact opens when it reaches zero, even with d > 0.
#pragma once

#include <algorithm>

namespace sideswipe::analytic {

/// Parameters of the effect contact law.
struct EffectContactLaw {
  double k1_N_per_m = 0.0;   ///< Linear stiffness [N/m].
  double k2_N_per_m2 = 0.0;  ///< Progressive stiffness [N/m^2].
  double c_N_s_per_m = 0.0;  ///< Contact damping [N s/m].
  double ku_over_k = 0.0;    ///< Unloading slope ratio (<= 1: no hysteresis) [-].

  bool Hysteresis() const { return ku_over_k > 1.0; }
  /// Loading force F_e(d) [N].
  double Elastic_N(double d_m) const { return d_m * (k1_N_per_m + k2_N_per_m2 * d_m); }
  /// Permanent set after loading to `d_max_m` [m].
  double PermanentSet_m(double d_max_m) const {
    if (!Hysteresis() || d_max_m <= 0.0) return 0.0;
    return d_max_m - Elastic_N(d_max_m) / (ku_over_k * k1_N_per_m);
  }
  /// Unclamped normal force [N] at overlap `d_m`, rate `d_rate_mps`, memory `d_max_m` [m].
  double Force_N(double d_m, double d_rate_mps, double d_max_m) const {
    double f = Elastic_N(d_m);
    if (Hysteresis() && d_m < d_max_m) {
      f = Elastic_N(d_max_m) + ku_over_k * k1_N_per_m * (d_m - d_max_m);
    }
    return f + c_N_s_per_m * d_rate_mps;
  }
};

}  // namespace sideswipe::analytic
