// Verifies Brach's planar impulse solution (analytic/impulse_impact.h) on the seven staged tests
// placed at first contact, in both ratio modes and at restitutions 0 and 0.3: the pair's linear
// momentum and its angular momentum about the impulse centre are the same before and after the
// impulse (to rounding); with restitution 0 and sticking the relative velocity of the material
// points at the centre is zero along the normal and along the plane; kinetic energy never rises;
// a sliding impulse's ratio is exactly mu; and on O3 the target delta-V equals the hand
// calculation of docs/impulse-model.md.
#include "analytic/impulse_impact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic/impulse_model.h"
#include "core/errors.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using sideswipe::testing::kStagedTests;
using sideswipe::testing::LoadTest;

// Momentum is conserved by construction: what remains is rounding on ~1e3 N s terms.
constexpr double kMomentumTolerance_Ns = 1e-9;
constexpr double kVelocityTolerance_mps = 1e-12;  // rounding on ~1 m/s velocities
constexpr double kEnergyRounding_J = 1e-9;        // rounding on ~1e3 J energies

struct Momentum {
  double px = 0.0, py = 0.0, h = 0.0;  // linear [N s], angular about the centre [N m s]
};

Momentum Add(Momentum m, const ImpulseBody& b, const core::PlanarVector& centre) {
  m.px += b.mass_kg * b.velocity_mps.x;
  m.py += b.mass_kg * b.velocity_mps.y;
  // h = I w + (r x m V), r from the centre to the CG (yaw clockwise, x forward, y right).
  const double rx = b.cg_m.x - centre.x, ry = b.cg_m.y - centre.y;
  m.h += b.yaw_inertia_kgm2 * b.yaw_rate_radps +
         b.mass_kg * (rx * b.velocity_mps.y - ry * b.velocity_mps.x);
  return m;
}

ImpulseBody After(ImpulseBody b, const ImpulseVelocity& v) {
  b.velocity_mps = v.velocity_mps;
  b.yaw_rate_radps = v.yaw_rate_radps;
  return b;
}

ImpulseProblem ProblemOf(const std::string& id, ImpulseRatioMode mode, double e) {
  ImpulseProblem p = ImpulseProblemAtFirstContact(LoadTest(id));
  p.mode = mode;
  p.restitution = e;
  return p;
}

TEST(ImpulseImpact, ConservesLinearAndAngularMomentumAndNeverAddsEnergy) {
  for (const std::string& id : kStagedTests) {
    for (ImpulseRatioMode mode : {ImpulseRatioMode::kSliding, ImpulseRatioMode::kSticking}) {
      for (double e : {0.0, 0.3}) {
        SCOPED_TRACE(id + (mode == ImpulseRatioMode::kSliding ? " sliding" : " sticking") +
                     " e=" + std::to_string(e));
        const ImpulseProblem p = ProblemOf(id, mode, e);
        const ImpulseSolution s = SolveImpulse(p);
        const ImpulseBody b1 = After(p.bullet, s.bullet), t1 = After(p.target, s.target);
        const Momentum before = Add(Add({}, p.bullet, p.centre_m), p.target, p.centre_m);
        const Momentum after = Add(Add({}, b1, p.centre_m), t1, p.centre_m);
        EXPECT_NEAR(after.px, before.px, kMomentumTolerance_Ns);
        EXPECT_NEAR(after.py, before.py, kMomentumTolerance_Ns);
        EXPECT_NEAR(after.h, before.h, kMomentumTolerance_Ns);
        // Each vehicle's own angular momentum about the centre is conserved too: the impulse
        // passes through the centre.
        const Momentum target_before = Add({}, p.target, p.centre_m);
        const Momentum target_after = Add({}, t1, p.centre_m);
        EXPECT_NEAR(target_after.h, target_before.h, kMomentumTolerance_Ns);
        const double energy_before =
            PlanarKineticEnergy_J(p.bullet) + PlanarKineticEnergy_J(p.target);
        const double energy_after = PlanarKineticEnergy_J(b1) + PlanarKineticEnergy_J(t1);
        EXPECT_LE(energy_after, energy_before + kEnergyRounding_J);
        EXPECT_GE(s.energy_loss_J, -kEnergyRounding_J);
        EXPECT_GT(s.normal_impulse_Ns, 0.0);
        // The normal law holds in every mode: v_n' = -e v_n.
        EXPECT_NEAR(s.normal_velocity_after_mps, -e * s.normal_velocity_before_mps,
                    kVelocityTolerance_mps);
      }
    }
  }
}

TEST(ImpulseImpact, PlasticStickingLeavesNoRelativeVelocityAtTheCentre) {
  for (const std::string& id : kStagedTests) {
    SCOPED_TRACE(id);
    const ImpulseProblem p = ProblemOf(id, ImpulseRatioMode::kSticking, 0.0);
    const ImpulseSolution s = SolveImpulse(p);
    const core::PlanarVector v =
        RelativeVelocityAt(After(p.bullet, s.bullet), After(p.target, s.target), p.centre_m);
    EXPECT_NEAR(v.x, 0.0, kVelocityTolerance_mps);
    EXPECT_NEAR(v.y, 0.0, kVelocityTolerance_mps);
    EXPECT_TRUE(s.sticks);
    EXPECT_DOUBLE_EQ(s.ratio, s.sticking_ratio);
  }
}

TEST(ImpulseImpact, SlidingRatioIsMuWhenStickingWouldNeedMore) {
  for (const std::string& id : kStagedTests) {
    SCOPED_TRACE(id);
    ImpulseProblem p = ProblemOf(id, ImpulseRatioMode::kSliding, 0.0);
    const ImpulseSolution s = SolveImpulse(p);
    // At 15 degrees the slip along the side is ~cot(15 deg) = 3.7 times the closing speed:
    // sticking needs a ratio well above the paper's mu = 0.5 (1.75 on O3), so every test slides.
    ASSERT_GT(std::abs(s.sticking_ratio), p.mu);
    EXPECT_FALSE(s.sticks);
    EXPECT_NEAR(std::abs(s.tangent_impulse_Ns / s.normal_impulse_Ns), p.mu, 1e-14);
    // The friction impulse acts the way sticking needs it and never reverses the slip (the slip
    // can still grow a little: the normal impulse alone changes it through K_nt).
    EXPECT_GT(s.tangent_impulse_Ns * s.sticking_ratio, 0.0);
    EXPECT_GT(s.tangent_velocity_after_mps * s.tangent_velocity_before_mps, 0.0);
    // A mu above the needed ratio sticks instead of reversing the slip.
    p.mu = 1.5 * std::abs(s.sticking_ratio);
    const ImpulseSolution high = SolveImpulse(p);
    EXPECT_TRUE(high.sticks);
    EXPECT_NEAR(high.tangent_velocity_after_mps, 0.0, kVelocityTolerance_mps);
  }
}

TEST(ImpulseImpact, O3TargetDeltaVMatchesTheHandCalculation) {
  // O3 (data/tests/O3.toml): target at rest at the origin, left side struck at x = 0, bullet at
  // 5.3 km/h and 15 deg, its right front corner at the side. n = (0, 1), t = (-1, 0); the target's
  // lever J r2 = (w_t/2, 0) has no normal part, so only the bullet's lever r1 = R(15 deg)(2.067,
  // 0.927) m = (1.75664, 1.43039) m enters K_nn and K_nt:
  //   K_nn - mu K_nt = 1/1542 + 1/1338 + (1.75664^2 - 0.5 * 1.75664 * 1.43039) / 2760
  //                  = 2.05873e-3 1/kg
  //   P_n = V sin(15 deg) / that = 1.47222 * 0.258819 / 2.05873e-3 = 185.08 N s
  //   target delta-V = P_n sqrt(1 + mu^2) / m_t = 185.08 * 1.118034 / 1338 = 0.15466 m/s
  //                  = 0.557 km/h
  const ImpulseProblem p = ProblemOf("O3", ImpulseRatioMode::kSliding, 0.0);
  const ImpulseSolution s = SolveImpulse(p);
  const double dv_mps = std::hypot(s.target.velocity_mps.x - p.target.velocity_mps.x,
                                   s.target.velocity_mps.y - p.target.velocity_mps.y);
  constexpr double kHandRounding = 2e-4;  // the hand calculation carries 5-6 digits
  EXPECT_NEAR(s.normal_impulse_Ns, 185.08, 185.08 * kHandRounding);
  EXPECT_NEAR(dv_mps, 0.15466, 0.15466 * kHandRounding);
}

TEST(ImpulseImpact, RefusesVehiclesThatDoNotClose) {
  ImpulseProblem p = ProblemOf("O3", ImpulseRatioMode::kSliding, 0.0);
  p.bullet.velocity_mps = {-p.bullet.velocity_mps.x, -p.bullet.velocity_mps.y};
  EXPECT_THROW(SolveImpulse(p), core::ModelError);
}

}  // namespace
}  // namespace sideswipe::analytic
