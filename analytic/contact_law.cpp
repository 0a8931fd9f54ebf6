// The contact law: see contact_law.h.
#include "analytic/contact_law.h"

#include <algorithm>
#include <string>

#include "core/errors.h"

namespace sideswipe::analytic {

ContactLaw::ContactLaw(double k1_N_per_m, double k2_N_per_m2, double c_N_s_per_m, double ku_over_k)
    : k1_N_per_m_(k1_N_per_m),
      k2_N_per_m2_(k2_N_per_m2),
      c_N_s_per_m_(c_N_s_per_m),
      ku_over_k_(ku_over_k) {}

ContactLaw::ContactLaw(std::vector<std::pair<double, double>> table_m_N, double k2_N_per_m2,
                       double c_N_s_per_m, double ku_over_k)
    : k2_N_per_m2_(k2_N_per_m2),
      c_N_s_per_m_(c_N_s_per_m),
      ku_over_k_(ku_over_k),
      table_m_N_(std::move(table_m_N)) {
  if (table_m_N_.size() < 2) {
    throw core::InputError("contact.table", std::to_string(table_m_N_.size()) + " points",
                           "at least two (deflection, force) points");
  }
  for (std::size_t i = 1; i < table_m_N_.size(); ++i) {
    if (!(table_m_N_[i].first > table_m_N_[i - 1].first)) {
      throw core::InputError("contact.table_deflection", std::to_string(table_m_N_[i].first),
                             "deflections strictly increasing");
    }
  }
  const auto& [d0, f0] = table_m_N_[0];
  const auto& [d1, f1] = table_m_N_[1];
  k1_N_per_m_ = (f1 - f0) / (d1 - d0);
}

ContactLaw ContactLaw::Of(const core::ForceLawSpec& spec, const core::EffectsParams& effects) {
  using Kind = core::ForceLawSpec::Kind;
  const double k2 = effects.progressive_k2_N_per_m2 +
                    (spec.kind == Kind::kQuadratic ? spec.quadratic_N_per_m2 : 0.0);
  const double c = effects.contact_damping_N_s_per_m +
                   (spec.kind == Kind::kSpringDashpot ? spec.damping_N_s_per_m : 0.0);
  if (spec.kind == Kind::kTabulated) {
    return ContactLaw(spec.table_m_N, k2, c, effects.hysteresis_ku_over_k);
  }
  return ContactLaw(spec.stiffness_N_per_m, k2, c, effects.hysteresis_ku_over_k);
}

double ContactLaw::Table_N(double d_m) const {
  const auto& p = table_m_N_;
  auto upper = std::upper_bound(p.begin(), p.end(), d_m,
                                [](double d, const auto& point) { return d < point.first; });
  std::size_t i = static_cast<std::size_t>(std::distance(p.begin(), upper));
  i = std::clamp<std::size_t>(i, 1, p.size() - 1);
  const auto& [d0, f0] = p[i - 1];
  const auto& [d1, f1] = p[i];
  return f0 + (f1 - f0) * (d_m - d0) / (d1 - d0);
}

double ContactLaw::PermanentSet_m() const {
  if (!Hysteresis() || d_max_m_ <= 0.0) return 0.0;
  return d_max_m_ - Elastic_N(d_max_m_) / (ku_over_k_ * k1_N_per_m_);
}

double ContactLaw::StoredEnergy_J(double d_m, double force_N) const {
  if (!(d_m > 0.0) || !(force_N > 0.0)) return 0.0;
  if (Hysteresis()) return 0.5 * force_N * force_N / (ku_over_k_ * k1_N_per_m_);
  const double quadratic_J = k2_N_per_m2_ * d_m * d_m * d_m / 3.0;
  if (table_m_N_.empty()) return 0.5 * k1_N_per_m_ * d_m * d_m + quadratic_J;
  // The table is piecewise linear: the trapezoid rule is its exact integral.
  double energy_J = 0.0, d0 = 0.0, f0 = Table_N(0.0);
  for (const auto& [d1, f1] : table_m_N_) {
    if (d1 <= 0.0) continue;
    const double d_end = std::min(d1, d_m);
    const double f_end = Table_N(d_end);
    energy_J += 0.5 * (f0 + f_end) * (d_end - d0);
    d0 = d_end;
    f0 = f_end;
    if (d1 >= d_m) break;
  }
  if (d0 < d_m) energy_J += 0.5 * (f0 + Table_N(d_m)) * (d_m - d0);
  return energy_J + quadratic_J;
}

}  // namespace sideswipe::analytic
