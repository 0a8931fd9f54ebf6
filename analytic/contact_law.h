// The normal force law of the lumped lateral contact stiffness, one object for the planar model
// and the 3-D scene's contact callback (docs/model.md "Contact between the vehicles", docs/
// docs/measured-data.md "The effects"). The paper's eq. 1 (F = k*d), the shape of its eq. 9 (a
// quadratic), a spring-dashpot or a (deflection, force) table, with the workflow's contact-law
// effects added on top:
//   elastic loading     F_e(d) = k1*d + k2*d^2, or the table's value plus k2*d^2 (the effect
//                       progressive_stiffness adds to k2)
//   contact_damping     F = F_e + c*dd/dt from first contact on (adds to the law's own c)
//   contact_hysteresis  below the deepest overlap d_max the force follows the unloading line of
//                       slope k_u = (k_u/k)*k1 through (d_max, F_e(d_max)) (k1: the law's
//                       initial slope), reaching zero at the permanent set
//                       d_p = d_max - F_e(d_max)/k_u; reloading follows the same line up to
//                       d_max, then F_e again.
// d_max is the law's own memory, committed once per accepted step (Commit). The planar model
// decides loading or unloading by its discrete mode (an event at the overlap's peak), the 3-D
// callback by the memory (d below d_max). The value is unclamped: the contact, not the law, clamps
// it at zero (no adhesion) and opens when it reaches zero, even with d > 0.
#pragma once

#include <utility>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::analytic {

class ContactLaw {
 public:
  /// F_e = k1*d + k2*d^2, plus c*dd/dt, with hysteresis when `ku_over_k` > 1.
  ContactLaw(double k1_N_per_m, double k2_N_per_m2 = 0.0, double c_N_s_per_m = 0.0,
             double ku_over_k = 0.0);
  /// A (deflection [m], force [N]) table from d = 0, sorted by deflection and continued along its
  /// last segment, plus the other terms. Throws core::InputError on fewer than two points or
  /// deflections not strictly increasing.
  explicit ContactLaw(std::vector<std::pair<double, double>> table_m_N, double k2_N_per_m2 = 0.0,
                      double c_N_s_per_m = 0.0, double ku_over_k = 0.0);
  /// The law a scenario names with the contact-law effects of `effects` added (rolling resistance
  /// and sprung-mass compliance are not contact laws and are ignored here).
  static ContactLaw Of(const core::ForceLawSpec& spec, const core::EffectsParams& effects = {});

  /// Elastic loading force F_e(d) [N] at overlap `d_m` [m].
  double Elastic_N(double d_m) const {
    return table_m_N_.empty() ? d_m * (k1_N_per_m_ + k2_N_per_m2_ * d_m)
                              : Table_N(d_m) + k2_N_per_m2_ * d_m * d_m;
  }
  /// Unclamped normal force [N] at overlap `d_m` [m] growing at `d_rate_mps` [m/s]; on the
  /// hysteresis unloading line when `unloading` (the planar model's mode) and d < d_max.
  double Force_N(double d_m, double d_rate_mps, bool unloading) const {
    double f = Elastic_N(d_m);
    if (unloading && Hysteresis() && d_m < d_max_m_) {
      f = Elastic_N(d_max_m_) + ku_over_k_ * k1_N_per_m_ * (d_m - d_max_m_);
    }
    return f + c_N_s_per_m_ * d_rate_mps;
  }
  /// The same, unloading whenever d is below the memory (the 3-D callback).
  double Force_N(double d_m, double d_rate_mps) const {
    return Force_N(d_m, d_rate_mps, d_m < d_max_m_);
  }
  /// Commits an accepted step's overlap `overlap_m` [m] to the memory (no-op without hysteresis).
  void Commit(double overlap_m) {
    if (Hysteresis() && overlap_m > d_max_m_) d_max_m_ = overlap_m;
  }

  bool Hysteresis() const { return ku_over_k_ > 1.0; }
  /// The law keeps memory that Commit updates.
  bool HasMemory() const { return Hysteresis(); }
  /// Deepest committed overlap d_max [m] (0 without hysteresis).
  double max_overlap_m() const { return d_max_m_; }
  /// Permanent set of the current memory, where the unloading line reaches zero [m].
  double PermanentSet_m() const;
  /// The energy the contact would give back unloading from overlap `d_m` [m] with the force
  /// `force_N` [N] it has there (the energy budget's stored part): with hysteresis down the
  /// unloading line, F^2/(2 k_u); else the elastic law's integral from 0 to d [J].
  double StoredEnergy_J(double d_m, double force_N) const;

 private:
  double Table_N(double d_m) const;

  double k1_N_per_m_ = 0.0;   ///< Initial slope [N/m] (a table's first segment).
  double k2_N_per_m2_ = 0.0;  ///< Quadratic term [N/m^2].
  double c_N_s_per_m_ = 0.0;  ///< Damping [N s/m].
  double ku_over_k_ = 0.0;    ///< Unloading slope over k1 (<= 1: no hysteresis) [-].
  std::vector<std::pair<double, double>> table_m_N_;  ///< Empty: polynomial law.
  double d_max_m_ = 0.0;                              ///< Memory [m].
};

}  // namespace sideswipe::analytic
