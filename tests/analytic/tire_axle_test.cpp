// Verifies the Table 1 solve of tire_axle: grip-grip axle forces equal the hand-computed moment
// balances; the kinematic relations of each slip state hold; the equations of motion balance.
#include "analytic/tire_axle.h"

#include <gtest/gtest.h>

#include "core/units.h"

namespace sideswipe::analytic {
namespace {

// Round-off of a few operations on forces of order 1e3 N.
constexpr double kForceTolerance_N = 1e-9;
constexpr double kAccelTolerance = 1e-12;

AxleModel Skylark() {
  AxleModel m;
  m.mass_kg = 1338.0;
  m.yaw_inertia_kgm2 = 2175.0;
  m.a_m = 0.998;
  m.b_m = 1.628;
  m.front_limit_N = 0.6 * 1338.0 * core::units::kG_mps2 * m.b_m / (m.a_m + m.b_m);
  m.rear_limit_N = 0.6 * 1338.0 * core::units::kG_mps2 * m.a_m / (m.a_m + m.b_m);
  return m;
}

TEST(TireAxle, GripGripForcesAreTheMomentBalancesAboutEachAxle) {
  const AxleModel m = Skylark();
  // A lateral push of 2000 N at 0.4 m ahead of the CG (Mz = 0.4 * 2000).
  const BodyWrench w{300.0, 2000.0, 0.4 * 2000.0};
  const AxleResponse r = SolveAxleForces(m, AxleMode::kGrip, AxleMode::kGrip, w, 0.0, 0.0);
  // Moments about the rear axle: F_f*L + Fy*(b + 0.4) = 0; about the front: F_r*L + Fy*(a - 0.4) =
  // 0.
  const double wheelbase_m = m.a_m + m.b_m;
  EXPECT_NEAR(r.front_force_N, -2000.0 * (m.b_m + 0.4) / wheelbase_m, kForceTolerance_N);
  EXPECT_NEAR(r.rear_force_N, -2000.0 * (m.a_m - 0.4) / wheelbase_m, kForceTolerance_N);
  EXPECT_DOUBLE_EQ(r.v_dot_mps2, 0.0);
  EXPECT_DOUBLE_EQ(r.r_dot_radps2, 0.0);
  EXPECT_NEAR(r.ax_mps2, 300.0 / m.mass_kg, kAccelTolerance);
}

TEST(TireAxle, FrontSlipTurnsAboutTheRearAxle) {
  const AxleModel m = Skylark();
  const BodyWrench w{0.0, 6000.0, 1.5 * 6000.0};
  const AxleResponse r = SolveAxleForces(m, AxleMode::kSlipNegative, AxleMode::kGrip, w, 1.0, 0.05);
  EXPECT_DOUBLE_EQ(r.front_force_N, -m.front_limit_N);
  EXPECT_NEAR(r.v_dot_mps2 - m.b_m * r.r_dot_radps2, 0.0, kAccelTolerance);
  // Equations of motion balance with the solved rear force.
  EXPECT_NEAR(m.mass_kg * r.ay_mps2, w.fy_N + r.front_force_N + r.rear_force_N, 1e-8);
  EXPECT_NEAR(m.yaw_inertia_kgm2 * r.r_dot_radps2,
              w.mz_Nm + m.a_m * r.front_force_N - m.b_m * r.rear_force_N, 1e-8);
}

TEST(TireAxle, RearSlipTurnsAboutTheFrontAxle) {
  // docs/model.md corrects eq. 5b: front grip / rear slip gives dv/dt = -a*dr/dt.
  const AxleModel m = Skylark();
  const BodyWrench w{0.0, 6000.0, -1.5 * 6000.0};
  const AxleResponse r =
      SolveAxleForces(m, AxleMode::kGrip, AxleMode::kSlipNegative, w, 1.0, -0.05);
  EXPECT_DOUBLE_EQ(r.rear_force_N, -m.rear_limit_N);
  EXPECT_NEAR(r.v_dot_mps2 + m.a_m * r.r_dot_radps2, 0.0, kAccelTolerance);
  EXPECT_NEAR(m.mass_kg * r.ay_mps2, w.fy_N + r.front_force_N + r.rear_force_N, 1e-8);
  EXPECT_NEAR(m.yaw_inertia_kgm2 * r.r_dot_radps2,
              w.mz_Nm + m.a_m * r.front_force_N - m.b_m * r.rear_force_N, 1e-8);
}

TEST(TireAxle, BothSlipUsesTheLimitsAndTheSums) {
  const AxleModel m = Skylark();
  const BodyWrench w{0.0, 9000.0, 500.0};
  const AxleResponse r =
      SolveAxleForces(m, AxleMode::kSlipNegative, AxleMode::kSlipNegative, w, 0.0, 0.0);
  EXPECT_NEAR(r.ay_mps2, (9000.0 - m.front_limit_N - m.rear_limit_N) / m.mass_kg, 1e-12);
  EXPECT_NEAR(r.r_dot_radps2,
              (500.0 - m.a_m * m.front_limit_N + m.b_m * m.rear_limit_N) / m.yaw_inertia_kgm2,
              1e-12);
}

TEST(TireAxle, LimitsFollowEquation4) {
  core::VehicleParams v;
  v.mass_kg = 1000.0;
  v.wheelbase_m = 2.5;
  v.cg_to_front_axle_m = 1.0;
  const AxleModel m = AxleModel::FromVehicle(v, 0.6);
  // eq. 4a: mu*W*b/L with b = 1.5; eq. 4b: mu*W*a/L.
  EXPECT_NEAR(m.front_limit_N, 0.6 * 1000.0 * core::units::kG_mps2 * 1.5 / 2.5, 1e-9);
  EXPECT_NEAR(m.rear_limit_N, 0.6 * 1000.0 * core::units::kG_mps2 * 1.0 / 2.5, 1e-9);
  EXPECT_TRUE(AxleModel::FromVehicle(v, 0.0).TiresOff());
}

}  // namespace
}  // namespace sideswipe::analytic
