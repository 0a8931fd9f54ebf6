// Lateral two-degree-of-freedom vehicle (docs/measured-data.md `sprung_mass_compliance`; the
// paper's Discussion: a 2-DOF lateral model gives more contact force early). The body (sprung
// mass m_s = 0.85*m) translates along body y by e relative to its wheels (unsprung m_u = 0.15*m)
// on k_s = m_s*(2*pi*f_s)^2 and c_s = 2*zeta_s*m_s*(2*pi*f_s), the lumped lateral compliance of
// suspension roll and tire sidewalls. Equations (body frame, shared yaw r, yaw inertia unchanged):
//   m_s*a_y,body = F_y,contact - F_s,       F_s = k_s*e + c_s*de/dt
//   m_u*(dv/dt + u*r) = F_f + F_r + F_s     (Table 1 on the wheels, limits from the total weight)
//   m*(du/dt - v*r) = F_x + m_s*2*r*de/dt   Iz*dr/dt = M_z,contact + a*F_f - b*F_r
// with a_y,body = dv/dt + d2e/dt2 + (u - r*e)*r; the body's velocity is (u - r*e, v + de/dt). The
// terms m_s*e*dr/dt (longitudinal) and m_s*e^2 (yaw inertia) are dropped (below 1e-3 of the
// contact terms for e of a few cm). The contact corner and the struck side move with the body.
#pragma once

#include <numbers>

namespace sideswipe::analytic {

inline constexpr double kSprungFraction = 0.85;  ///< Sprung share of the total mass [-].

/// Constants of one vehicle's body-on-wheels model.
struct SprungMassModel {
  double sprung_kg = 0.0;          ///< m_s [kg].
  double unsprung_kg = 0.0;        ///< m_u [kg].
  double stiffness_N_per_m = 0.0;  ///< k_s [N/m].
  double damping_N_s_per_m = 0.0;  ///< c_s [N s/m].

  /// From the total mass [kg], natural frequency [Hz] and damping ratio [-].
  static SprungMassModel Of(double mass_kg, double frequency_hz, double damping_ratio) {
    SprungMassModel m;
    m.sprung_kg = kSprungFraction * mass_kg;
    m.unsprung_kg = mass_kg - m.sprung_kg;
    const double omega = 2.0 * std::numbers::pi * frequency_hz;
    m.stiffness_N_per_m = m.sprung_kg * omega * omega;
    m.damping_N_s_per_m = 2.0 * damping_ratio * m.sprung_kg * omega;
    return m;
  }
  /// Suspension force on the wheels (and minus it on the body) along body y [N].
  double Force_N(double e_m, double e_rate_mps) const {
    return stiffness_N_per_m * e_m + damping_N_s_per_m * e_rate_mps;
  }
};

}  // namespace sideswipe::analytic
