// Force-deflection laws: see force_law.h.
#include "analytic/force_law.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace sideswipe::analytic {
std::string LinearSpringLaw::Describe() const {
  std::ostringstream out;
  out << "linear spring k = " << k_N_per_m_ << " N/m";
  return out.str();
}

std::string QuadraticSpringLaw::Describe() const {
  std::ostringstream out;
  out << "quadratic spring F = " << k1_ << "*d + " << k2_ << "*d^2 N";
  return out.str();
}

std::string SpringDashpotLaw::Describe() const {
  std::ostringstream out;
  out << "spring-dashpot k = " << k_ << " N/m, c = " << c_ << " N s/m";
  return out.str();
}

TabulatedLaw::TabulatedLaw(std::vector<std::pair<double, double>> points_m_N)
    : points_m_N_(std::move(points_m_N)) {
  if (points_m_N_.size() < 2) {
    throw core::InputError("contact.table", std::to_string(points_m_N_.size()) + " points",
                           "at least two (deflection, force) points");
  }
  for (std::size_t i = 1; i < points_m_N_.size(); ++i) {
    if (!(points_m_N_[i].first > points_m_N_[i - 1].first)) {
      throw core::InputError("contact.table_deflection", std::to_string(points_m_N_[i].first),
                             "deflections strictly increasing");
    }
  }
}

double TabulatedLaw::Force_N(double overlap_m, double) const {
  const auto& p = points_m_N_;
  auto upper = std::upper_bound(p.begin(), p.end(), overlap_m,
                                [](double d, const auto& point) { return d < point.first; });
  std::size_t i = static_cast<std::size_t>(std::distance(p.begin(), upper));
  i = std::clamp<std::size_t>(i, 1, p.size() - 1);
  const auto& [d0, f0] = p[i - 1];
  const auto& [d1, f1] = p[i];
  return f0 + (f1 - f0) * (overlap_m - d0) / (d1 - d0);
}

std::string TabulatedLaw::Describe() const {
  std::ostringstream out;
  out << "tabulated law, " << points_m_N_.size() << " points up to " << points_m_N_.back().first
      << " m, " << points_m_N_.back().second << " N";
  return out.str();
}

std::unique_ptr<ForceLaw> MakeForceLaw(const core::ForceLawSpec& spec) {
  using Kind = core::ForceLawSpec::Kind;
  switch (spec.kind) {
    case Kind::kLinear:
      return std::make_unique<LinearSpringLaw>(spec.stiffness_N_per_m);
    case Kind::kQuadratic:
      return std::make_unique<QuadraticSpringLaw>(spec.stiffness_N_per_m, spec.quadratic_N_per_m2);
    case Kind::kSpringDashpot:
      return std::make_unique<SpringDashpotLaw>(spec.stiffness_N_per_m, spec.damping_N_s_per_m);
    case Kind::kTabulated:
      return std::make_unique<TabulatedLaw>(spec.table_m_N);
  }
  throw core::InputError("contact.law: unknown force law");
}

}  // namespace sideswipe::analytic
