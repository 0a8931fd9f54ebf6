// Verifies that the scene's [effects] act in the scene3d model as they act in the planar spring
// model (the same contact law object in the contact callback, rolling resistance in the wheels'
// force solve), on test O3 in rigid mode. Each effect is compared as a change: the effect's run
// against the same model's run without it, 3-D change against planar change.
//
// Tolerance of a change, kChangeTolerance = 5 % of the planar change: the two models differ on O3
// without effects by 0.6 % in peak a_x and 0.4 % in the time to common velocity (within the
// cross-validation tolerances, scenes/cross_validation_tolerances.h); a change of several percent
// inherits that difference only at second order, and the 3-D overlap rate (the damper's input)
// comes from the bodies' velocities at the manifold points rather than the planar model's exact
// kinematics. Observed at the 0.5 ms step: within 1.2 % of the change (damping: peak a_x -6.98 %
// planar, -6.99 % 3-D; time to common velocity -15.4 %, -15.3 %; rolling resistance: target
// delta-V -16.3 %, -16.3 %). 5 % still fails when the effect is dropped (3-D change zero) or
// applied twice.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "tests/contact_opening.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::scenes {
namespace {

using models::ModelKind;
using testing::LoadTest;

/// Allowed |3-D change - planar change| over |planar change| [-] (see the file comment).
constexpr double kChangeTolerance = 0.05;

/// One run and its summary.
struct Outcome {
  core::Trajectory trajectory;
  core::Summary summary;
};

/// A model's runs of O3 without and with an effect.
struct EffectRuns {
  Outcome base, with;
};

EffectRuns RunBoth(ModelKind kind, const std::vector<std::string>& effect) {
  EffectRuns r;
  for (auto [set, out] :
       {std::pair{std::vector<std::string>{}, &r.base}, std::pair{effect, &r.with}}) {
    const core::Scenario s = LoadTest("O3", set);
    out->trajectory = models::Run(s, kind);
    out->summary = core::Summarize(out->trajectory, s);
  }
  return r;
}

using Quantity = std::function<double(const Outcome&)>;

/// Relative change of `q` from the base run to the effect's run [-].
double Change(const EffectRuns& r, const Quantity& q) {
  return (q(r.with) - q(r.base)) / std::abs(q(r.base));
}

/// The effect changes `q` by more than `smallest_change` in the planar model, and by the same
/// within kChangeTolerance in the 3-D one.
void ExpectSameChange(const EffectRuns& planar, const EffectRuns& scene3d, const Quantity& q,
                      double smallest_change, const char* what) {
  const double p = Change(planar, q), b = Change(scene3d, q);
  EXPECT_GT(std::abs(p), smallest_change) << what << ": the effect must show";
  EXPECT_NEAR(b, p, kChangeTolerance * std::abs(p))
      << what << ": planar " << p << ", scene3d " << b;
}

double PeakTargetAx(const Outcome& o) { return o.summary.target.peak_ax_mps2; }
double TargetDeltaV(const Outcome& o) { return o.summary.target.delta_v_mps; }
double BulletDeltaV(const Outcome& o) { return o.summary.bullet.delta_v_mps; }
double TimeToCommonVelocity(const Outcome& o) {
  return o.summary.contact.time_to_common_velocity_s;
}

TEST(Scene3dEffectsTest, ContactDampingChangesTheResultAsInThePlanarModel) {
  const std::vector<std::string> effect = {"effects.contact_damping_N_s_per_m=3000"};
  const EffectRuns p = RunBoth(ModelKind::kSpring, effect);
  const EffectRuns b = RunBoth(ModelKind::kScene3d, effect);
  ExpectSameChange(p, b, PeakTargetAx, 0.03, "peak target a_x");
  ExpectSameChange(p, b, TimeToCommonVelocity, 0.05, "time to common velocity");
  // Delta-V at common velocity is momentum exchange, which a damper does not change much: both
  // models change it by less than the cross-validation's delta-V tolerance (3 %), together.
  EXPECT_LT(std::abs(Change(p, TargetDeltaV)), 0.03);
  EXPECT_NEAR(Change(b, TargetDeltaV), Change(p, TargetDeltaV), 0.01) << "target delta-V";
  // The damper acts from first contact: within 2 ms the 3-D contact force is larger than without.
  ASSERT_GT(b.with.trajectory.samples.size(), 3u);
  EXPECT_GT(b.with.trajectory.samples[2].contact.normal_force_N,
            1.5 * b.base.trajectory.samples[2].contact.normal_force_N);
}

TEST(Scene3dEffectsTest, RollingResistanceChangesTheResultAsInThePlanarModel) {
  const double c_rr = 0.015;
  const std::vector<std::string> effect = {"effects.rolling_resistance_c_rr=0.015"};
  const EffectRuns p = RunBoth(ModelKind::kSpring, effect);
  const EffectRuns b = RunBoth(ModelKind::kScene3d, effect);
  ExpectSameChange(p, b, TargetDeltaV, 0.05, "target delta-V");
  ExpectSameChange(p, b, BulletDeltaV, 0.05, "bullet delta-V");
  ExpectSameChange(p, b, PeakTargetAx, 0.05, "peak target a_x");
  // Before the contact pushes hard, the rolling bullet decelerates at c_rr*g more than without
  // (the wheels' loads sum to its weight), within 5 %: the recorder's central differences.
  const std::size_t i = 5;  // 5 ms
  EXPECT_NEAR(
      b.with.trajectory.samples[i].bullet.ax_mps2 - b.base.trajectory.samples[i].bullet.ax_mps2,
      -c_rr * core::units::kG_mps2, 0.05 * c_rr * core::units::kG_mps2);
}

TEST(Scene3dEffectsTest, ProgressiveStiffnessStiffensTheContactAsInThePlanarModel) {
  const std::vector<std::string> effect = {"effects.progressive_stiffness_N_per_m2=1e6"};
  const EffectRuns p = RunBoth(ModelKind::kSpring, effect);
  const EffectRuns b = RunBoth(ModelKind::kScene3d, effect);
  ExpectSameChange(
      p, b, [](const Outcome& o) { return o.trajectory.key.peak_overlap_m; }, 0.02, "peak overlap");
  ExpectSameChange(
      p, b, [](const Outcome& o) { return o.trajectory.key.peak_normal_force_N; }, 0.02,
      "peak normal force");
}

TEST(Scene3dEffectsTest, HysteresisOpensTheContactAtThePermanentSet) {
  const double ku_over_k = 4.0;
  const core::Scenario s = LoadTest("O3", {"effects.ku_over_k=4"});
  const core::Trajectory t = models::Run(s, ModelKind::kScene3d);
  ASSERT_TRUE(t.key.separated);
  // Where the contact opens by unloading, the overlap is near the permanent set
  // d_max*(1 - k/k_u) of the linear law, not zero (half of it at least, as in the planar test).
  EXPECT_GT(testing::OverlapWhereContactOpens_m(t),
            0.5 * (1.0 - 1.0 / ku_over_k) * t.key.peak_overlap_m);
}

}  // namespace
}  // namespace sideswipe::scenes
