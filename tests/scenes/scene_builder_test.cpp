// Verifies the building of the 3-D scene (scenes/scene_builder.h): both vehicles start exactly
// where and how the planar model starts them (the same impact setup), at their static ride
// heights on wheel loads that carry their weights in the static axle split; the [scene3d] mode
// picks the suspension; settings the fixed step cannot resolve are refused naming the key; the
// scene's effects reach the contact's law and the wheels.
#include "scenes/scene_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/impact_setup.h"
#include "core/errors.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::scenes {
namespace {

using testing::LoadTest;

/// Positions and velocities are set, not integrated, before the first step [m, m/s, rad].
constexpr double kPlacement = 1e-9;
/// Rigid mode rides within this of the static CG height [m].
constexpr double kRideHeight_m = 1e-3;
/// Wheel loads settle within this fraction of the weight [-] ...
constexpr double kLoadFraction = 0.01;
/// ... within 0.2 s at the 0.5 ms step [-].
constexpr int kSettleSteps = 400;

void ExpectPlacedAt(const SceneVehicle& vehicle, const analytic::PlanarBodyState& start) {
  const RigVehicleState s = vehicle.State();
  EXPECT_NEAR(s.planar.x_m, start.x_m, kPlacement);
  EXPECT_NEAR(s.planar.y_m, start.y_m, kPlacement);
  EXPECT_NEAR(s.planar.psi_rad, start.psi_rad, kPlacement);
  EXPECT_NEAR(s.planar.u_mps, start.u_mps, kPlacement);
  EXPECT_NEAR(s.planar.v_mps, start.v_mps, kPlacement);
  EXPECT_NEAR(s.planar.r_radps, start.r_radps, kPlacement);
  EXPECT_NEAR(s.heave_m, 0.0, kPlacement);  // CG at its static height
  EXPECT_NEAR(s.attitude.roll_rad, 0.0, kPlacement);
  EXPECT_NEAR(s.attitude.pitch_rad, 0.0, kPlacement);
}

TEST(SceneBuilderTest, VehiclesStartAsThePlanarModelPlacesThem) {
  for (const std::string& id : testing::kStagedTests) {
    SCOPED_TRACE(id);
    const core::Scenario s = LoadTest(id);
    const Scene3d scene(s);
    const analytic::ImpactSetup setup = analytic::PlaceVehicles(s);
    ExpectPlacedAt(scene.bullet(), setup.bullet);
    ExpectPlacedAt(scene.target(), setup.target);
    EXPECT_EQ(scene.setup().geometry.corner_x_m, setup.geometry.corner_x_m);
    EXPECT_EQ(scene.setup().geometry.sigma, setup.geometry.sigma);
  }
}

TEST(SceneBuilderTest, WheelsCarryTheWeightInTheStaticAxleSplitAtRideHeight) {
  const core::Scenario s = LoadTest("O3");
  Scene3d scene(s);
  const double g = core::units::kG_mps2;
  for (const SceneVehicle* v : {&scene.bullet(), &scene.target()}) {
    const core::VehicleParams& p = v->params();
    const double weight_N = p.mass_kg * g;
    const double b = p.CgToRearAxle_m(), a = p.cg_to_front_axle_m;
    // Front wheels W*b/(2L) each, rear W*a/(2L): the two axles' static split (moments about CG).
    EXPECT_NEAR(v->StaticWheelLoad_N(0), 0.5 * weight_N * b / p.wheelbase_m, 1e-9 * weight_N);
    EXPECT_NEAR(v->StaticWheelLoad_N(3), 0.5 * weight_N * a / p.wheelbase_m, 1e-9 * weight_N);
    EXPECT_NEAR(v->StaticWheelLoad_N(0) + v->StaticWheelLoad_N(1) + v->StaticWheelLoad_N(2) +
                    v->StaticWheelLoad_N(3),
                weight_N, 1e-9 * weight_N);
  }
  // The bodies ride at their static height throughout; the wheel loads start about 7 % above
  // the weight (the raycast dampers' first response) and settle onto it within 0.12 s (rigid
  // mode, 15 Hz, damping ratio 0.7), while the contact pushes sideways.
  for (int i = 0; i < kSettleSteps; ++i) {
    scene.world().Step();
    for (const SceneVehicle* v : {&scene.bullet(), &scene.target()}) {
      ASSERT_NEAR(v->State().heave_m, 0.0, kRideHeight_m) << "step " << i;
    }
  }
  for (const SceneVehicle* v : {&scene.bullet(), &scene.target()}) {
    const double weight_N = v->params().mass_kg * g;
    EXPECT_NEAR(v->TotalWheelLoad_N(), weight_N, kLoadFraction * weight_N);
  }
}

TEST(SceneBuilderTest, ModePicksTheSuspension) {
  const core::Scenario rigid = LoadTest("O3", {"scene3d.mode=\"rigid\""});
  const core::Scenario car = LoadTest("O3", {"scene3d.mode=\"suspension\""});
  EXPECT_EQ(SuspensionOf(rigid, 1).frequency_hz, rigid.scene3d.rigid_frequency_hz);
  EXPECT_EQ(SuspensionOf(car, 1).frequency_hz, car.suspension.ride[1].frequency_hz);
  EXPECT_EQ(SuspensionOf(car, 0).damping_ratio, car.suspension.ride[0].damping_ratio);
  EXPECT_GT(SuspensionOf(rigid, 0).frequency_hz, 5.0 * SuspensionOf(car, 0).frequency_hz);
}

TEST(SceneBuilderTest, StickTooFastForTheStepIsRefusedNamingTheKey) {
  // omega*dt above 0.5 at the 0.5 ms step: above 0.5 / (2 pi 0.0005) = 159 Hz.
  const core::Scenario s = LoadTest("O3", {"scene3d.stick_frequency_hz=400"});
  try {
    const Scene3d scene(s);
    FAIL() << "not refused";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene3d.stick_frequency_hz"), std::string::npos)
        << e.what();
  }
}

TEST(SceneBuilderTest, SprungMassComplianceIsRefusedNotDropped) {
  EXPECT_THROW(Scene3d(LoadTest("O3", {"effects.sprung_frequency_hz=2"})), core::InputError);
}

TEST(SceneBuilderTest, TheContactLawCarriesTheScenesContactEffects) {
  const Scene3d plain(LoadTest("O3"));
  EXPECT_FALSE(plain.contact().law().HasMemory());
  const Scene3d hysteresis(LoadTest("O3", {"effects.ku_over_k=4"}));
  EXPECT_TRUE(hysteresis.contact().law().HasMemory());
  // Damping adds c*dd/dt to the law: at zero overlap the force is the damper's alone.
  const Scene3d damped(LoadTest("O3", {"effects.contact_damping_N_s_per_m=3000"}));
  EXPECT_NEAR(damped.contact().law().Force_N(0.0, 0.1), 300.0, 1e-9);
  EXPECT_EQ(plain.contact().law().Force_N(0.0, 0.1), 0.0);
}

}  // namespace
}  // namespace sideswipe::scenes
