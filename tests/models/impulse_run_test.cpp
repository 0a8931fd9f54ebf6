// Verifies the impulse model through the one entry point (models::Run, ModelKind::kImpulse) on the
// seven staged tests: the run records model "impulse", an event "impulse" at t = 0, a first sample
// with the pre-impact velocities, and a target delta-V in the summary equal to the impulse's; the
// summary.json has the same delta_v_kph keys as the pulse models and null for the pulse keys; the
// post-impact motion on the tires never adds kinetic energy; an effect is refused with an
// InputError naming the model and the key, before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "analytic/impulse_model.h"
#include "core/errors.h"
#include "core/trajectory_io.h"
#include "core/trajectory_summary.h"
#include "models/model_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::models {
namespace {

using sideswipe::testing::kStagedTests;
using sideswipe::testing::LoadTest;

constexpr double kRounding_mps = 1e-12;  // the summary copies the impulse's delta-V
// The dense-output samples of the free run lose energy only to the sliding tires; a rise above
// this would be the integrator adding energy (its local tolerance is 1e-7 relative).
constexpr double kEnergyTolerance_J = 1e-3;

double Energy_J(const core::Scenario& sc, const core::Sample& s) {
  double e = 0.0;
  for (int v = 0; v < 2; ++v) {
    const core::VehicleSample& vs = v == 0 ? s.bullet : s.target;
    const core::VehicleParams& p = v == 0 ? sc.bullet : sc.target;
    e += 0.5 * p.mass_kg * (vs.u_mps * vs.u_mps + vs.v_mps * vs.v_mps) +
         0.5 * p.yaw_inertia_kgm2 * vs.r_radps * vs.r_radps;
  }
  return e;
}

TEST(ImpulseRun, RunsTheSevenTestsWithAnImpulseAtTimeZero) {
  for (const std::string& id : kStagedTests) {
    SCOPED_TRACE(id);
    const core::Scenario sc = LoadTest(id);
    const core::Trajectory t = models::Run(sc, ModelKind::kImpulse);
    EXPECT_EQ(t.model, "impulse");
    EXPECT_FALSE(t.has_pulse);
    ASSERT_FALSE(t.events.empty());
    EXPECT_EQ(t.events.front().what, "impulse");
    EXPECT_EQ(t.events.front().t_s, 0.0);
    ASSERT_GE(t.samples.size(), 2u);
    // First sample: the pre-impact state (bullet at its approach speed, target as given).
    EXPECT_NEAR(std::hypot(t.samples[0].bullet.u_mps, t.samples[0].bullet.v_mps),
                sc.impact.approach_speed_mps, kRounding_mps);
    const analytic::ImpulseSolution s =
        analytic::SolveImpulse(analytic::ImpulseProblemAtFirstContact(sc));
    const core::Summary summary = core::Summarize(t, sc);
    const double dv_mps =
        std::hypot(s.target.velocity_mps.x - sc.impact.target_speed_mps, s.target.velocity_mps.y);
    EXPECT_NEAR(summary.target.delta_v_mps, dv_mps, kRounding_mps);
    // Energy: the impulse loses it (impulse_impact_test), the tires after it only take it away.
    for (std::size_t k = 2; k < t.samples.size(); ++k) {
      ASSERT_LE(Energy_J(sc, t.samples[k]), Energy_J(sc, t.samples[k - 1]) + kEnergyTolerance_J)
          << "at t = " << t.samples[k].t_s;
    }
    EXPECT_LT(Energy_J(sc, t.samples[1]), Energy_J(sc, t.samples[0]));
  }
}

TEST(ImpulseRun, SummaryJsonHasDeltaVAndNullPulseKeys) {
  const core::Scenario sc = LoadTest("O3");
  const core::Trajectory t = models::Run(sc, ModelKind::kImpulse);
  const nlohmann::json doc =
      nlohmann::json::parse(core::SummaryJson(core::Summarize(t, sc), sc, t, "test"));
  EXPECT_EQ(doc["model"], "impulse");
  for (const char* vehicle : {"target", "bullet"}) {
    EXPECT_TRUE(doc[vehicle]["delta_v_kph"].is_number());
    EXPECT_TRUE(doc[vehicle]["peak_ax_g"].is_null());
    EXPECT_TRUE(doc[vehicle]["peak_ay_g"].is_null());
    EXPECT_TRUE(doc[vehicle]["final_x_m"].is_number());
  }
  for (const char* key : {"duration_s", "sliding_distance_m", "time_to_common_velocity_s"}) {
    EXPECT_TRUE(doc["contact"][key].is_null()) << key;
  }
  // The spring model's summary has numbers there.
  const core::Trajectory spring = models::Run(sc, ModelKind::kSpring);
  const nlohmann::json spring_doc =
      nlohmann::json::parse(core::SummaryJson(core::Summarize(spring, sc), sc, spring, "test"));
  EXPECT_TRUE(spring_doc["contact"]["duration_s"].is_number());
  EXPECT_TRUE(spring_doc["target"]["peak_ax_g"].is_number());
}

TEST(ImpulseRun, RefusesEffectsNamingModelAndKey) {
  const core::Scenario sc = LoadTest("O3", {"effects.rolling_resistance_c_rr=0.01"});
  try {
    models::Run(sc, ModelKind::kImpulse);
    FAIL() << "an effect ran with the impulse model";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("effects.rolling_resistance_c_rr"), std::string::npos) << what;
    EXPECT_NE(what.find("impulse"), std::string::npos) << what;
  }
}

TEST(ImpulseRun, ParsesItsName) {
  EXPECT_EQ(ParseModelKind("impulse"), ModelKind::kImpulse);
  EXPECT_EQ(ModelName(ModelKind::kImpulse), "impulse");
}

}  // namespace
}  // namespace sideswipe::models
