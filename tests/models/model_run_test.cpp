// Verifies the one entry point of the model layer (models::Run, docs/architecture.md "The one entry
// point") on the shipped O3 scene: every kind runs through it and records its own name; no kind
// gives the target more delta-V than a common-velocity exchange of the pair's x momentum allows;
// the crush model fills its crush profile, and the damage length is the crushed extent of it; the
// 3-D scene in suspension mode fills the roll channel, which the planar kinds leave at zero; an
// effect a model cannot apply is refused with an InputError naming the key and the model, before
// anything runs; and a second run into the same caller-owned Trajectory, after a run of another
// scene in between, gives the same samples, events and key instants as the first.
#include "models/model_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::models {
namespace {

using sideswipe::testing::LoadTest;

/// Target delta-V of a pair that reaches a common velocity along the target's x (the tires give no
/// longitudinal force, docs/model.md "Tires"), for a target at rest [m/s].
double MomentumBoundDeltaV_mps(const core::Scenario& sc) {
  const double mb = sc.bullet.mass_kg, mt = sc.target.mass_kg;
  return mb / (mb + mt) * sc.impact.approach_speed_mps * std::cos(sc.impact.approach_angle_rad);
}

/// Largest |roll| of the target over the run [rad].
double PeakTargetRoll_rad(const core::Trajectory& t) {
  double peak = 0.0;
  for (const core::Sample& s : t.samples) peak = std::max(peak, std::abs(s.target.roll_rad));
  return peak;
}

TEST(ModelRun, EveryKindRunsThroughTheEntryPointAndRecordsItsName) {
  const core::Scenario sc = LoadTest("O3");
  ASSERT_DOUBLE_EQ(sc.impact.target_speed_mps, 0.0);  // the bound below is for a target at rest
  const double bound_mps = MomentumBoundDeltaV_mps(sc);
  for (ModelKind kind : AllModelKinds()) {
    const core::Trajectory t = models::Run(sc, kind);
    EXPECT_EQ(t.model, ModelName(kind));
    ASSERT_GT(t.samples.size(), 100u) << t.model;
    const core::Summary s = core::Summarize(t, sc);
    // Momentum bound: the first common velocity ends the pulse before the pair shares one velocity,
    // so the target's delta-V stays below it (O3: about 83 % of it in every pulse model; the
    // impulse at the paper's mu gives about 20 %, docs/impulse-model.md).
    EXPECT_GT(s.target.delta_v_mps, (t.has_pulse ? 0.5 : 0.1) * bound_mps)
        << t.model << ": the strike moved the target";
    EXPECT_LT(s.target.delta_v_mps, bound_mps) << t.model;
  }
}

TEST(ModelRun, CrushModelFillsItsProfileAndTakesItsDamageLengthFromIt) {
  const core::Scenario sc = LoadTest("O3");
  const core::Trajectory t = models::Run(sc, ModelKind::kSmac);
  ASSERT_FALSE(t.target_crush.empty());
  ASSERT_FALSE(t.bullet_crush.empty());
  double lo_m = 1e9, hi_m = -1e9, deepest_m = 0.0;
  for (const core::CrushPoint& p : t.target_crush) {
    EXPECT_LE(p.crush_m, p.max_crush_m + 1e-12) << "restitution only gives crush back";
    if (p.crush_m <= 0.0) continue;
    lo_m = std::min(lo_m, p.position_m - 0.5 * p.width_m);
    hi_m = std::max(hi_m, p.position_m + 0.5 * p.width_m);
    deepest_m = std::max(deepest_m, p.crush_m);
  }
  ASSERT_GT(deepest_m, 0.0) << "a 5.3 km/h strike leaves permanent crush";
  // The crushed extent lies on the target's side, inside its length.
  EXPECT_GE(lo_m, sc.target.RearX_m() - 0.1);
  EXPECT_LE(hi_m, sc.target.FrontX_m() + 0.1);
  const core::Summary s = core::Summarize(t, sc);
  EXPECT_NEAR(s.contact.damage_length_m, hi_m - lo_m, 1e-12);
  // The planar spring model has no crush profile.
  EXPECT_TRUE(models::Run(sc, ModelKind::kSpring).target_crush.empty());
}

TEST(ModelRun, Scene3dRecordsRollWhichThePlanarKindsLeaveAtZero) {
  const core::Scenario sc = LoadTest("O3", {"scene3d.mode=\"suspension\""});
  const core::Trajectory t = models::Run(sc, ModelKind::kScene3d);
  // O3 in suspension mode: the target rolls about 3 deg (results/REPORT.md "Roll study"); one
  // degree is far above the 0.1 deg of rigid mode and far below the report's figure.
  const double one_deg = std::numbers::pi / 180.0;
  EXPECT_GT(PeakTargetRoll_rad(t), one_deg);
  EXPECT_EQ(PeakTargetRoll_rad(models::Run(sc, ModelKind::kSpring)), 0.0);
  EXPECT_EQ(PeakTargetRoll_rad(models::Run(sc, ModelKind::kSmac)), 0.0);
}

/// Runs `kind` on `sc` expecting a refusal; returns the message.
std::string Refusal(const core::Scenario& sc, ModelKind kind) {
  core::Trajectory t;
  t.model = "untouched";
  try {
    models::Run(sc, kind, t);
  } catch (const core::InputError& e) {
    EXPECT_EQ(t.model, "untouched") << "refused before it ran";
    EXPECT_TRUE(t.samples.empty());
    return e.what();
  }
  ADD_FAILURE() << ModelName(kind) << " ran a scene it should refuse";
  return "";
}

TEST(ModelRun, AnEffectAModelCannotApplyIsRefusedNamingKeyAndModel) {
  // The crush contact has its own force law, so a contact-law effect cannot act in it.
  const std::string smac =
      Refusal(LoadTest("O3", {"effects.contact_damping_N_s_per_m=3000"}), ModelKind::kSmac);
  EXPECT_NE(smac.find("effects.contact_damping_N_s_per_m"), std::string::npos) << smac;
  EXPECT_NE(smac.find("smac"), std::string::npos) << smac;
  EXPECT_NE(smac.find("O3.toml"), std::string::npos) << smac;
  // The 3-D bodies already ride on suspensions: the planar stand-in for them is refused there.
  const std::string scene3d =
      Refusal(LoadTest("O3", {"effects.sprung_frequency_hz=2"}), ModelKind::kScene3d);
  EXPECT_NE(scene3d.find("effects.sprung_frequency_hz"), std::string::npos) << scene3d;
  EXPECT_NE(scene3d.find("scene3d"), std::string::npos) << scene3d;
  // The spring model applies both.
  EXPECT_NO_THROW(RequireCanRun(
      LoadTest("O3", {"effects.contact_damping_N_s_per_m=3000", "effects.sprung_frequency_hz=2"}),
      ModelKind::kSpring));
}

TEST(ModelRun, CrushModelWithoutItsSectionIsRefused) {
  core::Scenario sc = LoadTest("O3");
  sc.smac.given = false;
  try {
    models::Run(sc, ModelKind::kSmac);
    ADD_FAILURE() << "the crush model ran without its [smac] parameters";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[smac]"), std::string::npos) << e.what();
  }
}

TEST(ModelKind, NamesRoundTripAndBulletSuggestsScene3d) {
  for (ModelKind kind : AllModelKinds()) EXPECT_EQ(ParseModelKind(ModelName(kind)), kind);
  try {
    ParseModelKind("bullet", "--model");
    ADD_FAILURE() << "\"bullet\" is the striking vehicle, not a model";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--model"), std::string::npos) << message;
    EXPECT_NE(message.find("scene3d"), std::string::npos) << message;
  }
  EXPECT_THROW(ParseModelKinds("spring,edsmac"), core::InputError);
  EXPECT_EQ(ParseModelKinds("smac,scene3d,spring").size(), 3u);
}

/// Every number a vehicle sample records.
constexpr double core::VehicleSample::*kVehicleNumbers[] = {
    &core::VehicleSample::x_m,
    &core::VehicleSample::y_m,
    &core::VehicleSample::psi_rad,
    &core::VehicleSample::u_mps,
    &core::VehicleSample::v_mps,
    &core::VehicleSample::r_radps,
    &core::VehicleSample::ax_mps2,
    &core::VehicleSample::ay_mps2,
    &core::VehicleSample::yaw_accel_radps2,
    &core::VehicleSample::front_axle_force_N,
    &core::VehicleSample::rear_axle_force_N,
    &core::VehicleSample::roll_rad,
    &core::VehicleSample::pitch_rad,
    &core::VehicleSample::heave_m};
/// Every number a contact sample records.
constexpr double core::ContactSample::*kContactNumbers[] = {
    &core::ContactSample::overlap_m,       &core::ContactSample::normal_force_N,
    &core::ContactSample::tangent_force_N, &core::ContactSample::position_m,
    &core::ContactSample::height_m,        &core::ContactSample::max_crush_m};

/// Field-by-field equality of two samples (bit-identical doubles, same discrete states).
void ExpectSameSample(const core::Sample& a, const core::Sample& b, const std::string& where) {
  EXPECT_EQ(a.t_s, b.t_s) << where;
  for (const auto& [x, y] : {std::pair{&a.bullet, &b.bullet}, std::pair{&a.target, &b.target}}) {
    for (double core::VehicleSample::*m : kVehicleNumbers) EXPECT_EQ(x->*m, y->*m) << where;
    EXPECT_EQ(x->front_axle, y->front_axle) << where;
    EXPECT_EQ(x->rear_axle, y->rear_axle) << where;
  }
  for (double core::ContactSample::*m : kContactNumbers) {
    EXPECT_EQ(a.contact.*m, b.contact.*m) << where;
  }
  EXPECT_EQ(a.contact.state, b.contact.state) << where;
}

TEST(ModelRun, ASecondRunIntoTheSameTrajectoryGivesTheSameResult) {
  const core::Scenario o3 = LoadTest("O3");
  const core::Scenario m6 = LoadTest("M6");
  for (ModelKind kind : AllModelKinds()) {
    const std::string name = ModelName(kind);
    const core::Trajectory first = models::Run(o3, kind);
    core::Trajectory reused;
    models::Run(m6, kind, reused);  // another scene first: longer run, other events, other crush
    models::Run(o3, kind, reused);
    ASSERT_EQ(reused.samples.size(), first.samples.size()) << name;
    for (std::size_t i = 0; i < first.samples.size(); ++i) {
      ExpectSameSample(first.samples[i], reused.samples[i], name + " sample " + std::to_string(i));
      if (::testing::Test::HasFailure()) return;  // one sample's report is enough
    }
    ASSERT_EQ(reused.events.size(), first.events.size()) << name;
    for (std::size_t i = 0; i < first.events.size(); ++i) {
      EXPECT_EQ(reused.events[i].t_s, first.events[i].t_s) << name;
      EXPECT_EQ(reused.events[i].what, first.events[i].what) << name;
    }
    EXPECT_EQ(reused.key.common_velocity_t_s, first.key.common_velocity_t_s) << name;
    EXPECT_EQ(reused.key.min_position_m, first.key.min_position_m) << name;
    EXPECT_EQ(reused.key.max_position_m, first.key.max_position_m) << name;
    EXPECT_EQ(reused.key.end_reason, first.key.end_reason) << name;
    ASSERT_EQ(reused.target_crush.size(), first.target_crush.size()) << name;
    for (std::size_t i = 0; i < first.target_crush.size(); ++i) {
      EXPECT_EQ(reused.target_crush[i].crush_m, first.target_crush[i].crush_m) << name;
    }
  }
}

}  // namespace
}  // namespace sideswipe::models
