// The physics checks (see physics_checks.h).
//
// The momentum bound of one contact episode: for two bodies that meet at a point with relative
// velocity w, any impulse J that creates no energy satisfies J.w + J^T K J / 2 <= 0, where K, the
// inverse effective mass matrix at the point, is at least I/m_red (m_red = m_b m_t/(m_b + m_t); the
// bodies' rotation only adds to K). Hence |J| <= 2 m_red |w|: full rebound, or a slide brought to a
// stop, at most. The struck car's share is |dV| <= 2 m_b/(m_b + m_t) |w|. The check reads the
// delta-V the summary reports, up to the episode's common velocity (after it the contact carries
// the tires' forces from one car to the other, which is no longer the collision's momentum); over
// that time the tires act too, so a run can break it only by the contact feeding on them (a driver
// steering into the other car) or by two contacts counted as one.
#include "core/physics_checks.h"

#include <cmath>
#include <string>

namespace sideswipe::core {

std::vector<PhysicsCheck> PhysicsChecks(const Trajectory& trajectory, const Scenario& scenario) {
  std::vector<PhysicsCheck> checks;
  if (!trajectory.energy) return checks;
  const EnergyBudget& e = *trajectory.energy;
  const double scale_J = std::max(e.kinetic_before_J, 1.0);
  if (!e.closed_by_remainder) {
    PhysicsCheck c{"energy_budget",
                   std::abs(e.Residual_J()) / scale_J,
                   kEnergyBudgetTolerance,
                   "1",
                   true,
                   "|kinetic before - kinetic after - contact - tires - other - stored| over the "
                   "kinetic energy before"};
    c.passed = c.value <= c.bound;
    checks.push_back(c);
  }
  PhysicsCheck dissipates{"contact_dissipates",
                          -e.contact_J / scale_J,
                          kEnergyBudgetTolerance,
                          "1",
                          true,
                          "energy the contact gave the cars over the kinetic energy before (a "
                          "contact cannot create energy)"};
  dissipates.passed = dissipates.value <= dissipates.bound;
  checks.push_back(dissipates);
  if (trajectory.model == "impulse") {
    // The impulse model ends the contact at t = 0; its run-out must not bring the striking corner
    // back into the struck side, or the contact went on and the impulse is not the collision's.
    PhysicsCheck c{"impulse_contact_ends",
                   trajectory.key.reentry_depth_m,
                   kReentryTolerance_m,
                   "m",
                   true,
                   "how deep the striking corner comes back into the struck car after the "
                   "impulse (the contact went on where it does)"};
    c.passed = c.value <= c.bound;
    checks.push_back(c);
  }
  const double m_b = scenario.bullet.mass_kg, m_t = scenario.target.mass_kg;
  for (std::size_t i = 0; i < trajectory.contacts.size(); ++i) {
    const ContactEpisode& ep = trajectory.contacts[i];
    if (!ep.applied) {
      checks.push_back({"contact_" + std::to_string(i + 1) + "_applied", 1.0, 0.0, "1", false,
                        "contact " + std::to_string(i + 1) + " (" + ep.corner + " on " + ep.side +
                            ") was not applied: the run ended there"});
      continue;
    }
    PhysicsCheck c;
    c.name = "momentum_bound_contact_" + std::to_string(i + 1);
    c.value = ep.target_delta_v_mps;
    const double striker_kg = ep.struck_is_target ? m_b : m_t;
    c.bound = 2.0 * striker_kg / (m_b + m_t) * ep.closing_speed_mps;
    c.unit = "m/s";
    c.what = "the struck car's delta-V in contact " + std::to_string(i + 1) + " (" + ep.corner +
             " on " + ep.side + ") against full rebound at its closing speed";
    // A hair of tolerance: the bound is exact and a full-rebound contact meets it.
    c.passed = c.value <= c.bound * (1.0 + kEnergyBudgetTolerance) + 1e-9;
    checks.push_back(c);
  }
  return checks;
}

bool AllPassed(const std::vector<PhysicsCheck>& checks) {
  for (const PhysicsCheck& c : checks) {
    if (!c.passed) return false;
  }
  return true;
}

}  // namespace sideswipe::core
