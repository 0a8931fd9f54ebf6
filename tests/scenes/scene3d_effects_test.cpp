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

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::scenes {
namespace {

using models::ModelKind;
using testing::LoadTest;

/// Allowed |3-D change - planar change| over |planar change| [-] (see the file comment).
constexpr double kChangeTolerance = 0.05;

struct Changes {
  double planar = 0.0;   ///< Relative change of the quantity in the spring model [-].
  double scene3d = 0.0;  ///< The same in the scene3d model [-].
};

struct EffectRuns {
  core::Summary base, with;
  core::Trajectory base_run, with_run;
};

EffectRuns RunBoth(ModelKind kind, const std::vector<std::string>& effect) {
  const core::Scenario base = LoadTest("O3");
  const core::Scenario with = LoadTest("O3", effect);
  EffectRuns r;
  r.base_run = models::Run(base, kind);
  r.with_run = models::Run(with, kind);
  r.base = core::Summarize(r.base_run, base);
  r.with = core::Summarize(r.with_run, with);
  return r;
}

double Change(double base, double with) { return (with - base) / std::abs(base); }

void ExpectSameChange(const Changes& c, double smallest_planar_change, const char* what) {
  EXPECT_GT(std::abs(c.planar), smallest_planar_change) << what << ": the effect must show";
  EXPECT_NEAR(c.scene3d, c.planar, kChangeTolerance * std::abs(c.planar))
      << what << ": planar " << c.planar << ", scene3d " << c.scene3d;
}

TEST(Scene3dEffectsTest, ContactDampingChangesTheResultAsInThePlanarModel) {
  const std::vector<std::string> effect = {"effects.contact_damping_N_s_per_m=3000"};
  const EffectRuns p = RunBoth(ModelKind::kSpring, effect);
  const EffectRuns b = RunBoth(ModelKind::kScene3d, effect);
  ExpectSameChange({Change(p.base.target.peak_ax_mps2, p.with.target.peak_ax_mps2),
                    Change(b.base.target.peak_ax_mps2, b.with.target.peak_ax_mps2)},
                   0.03, "peak target a_x");
  ExpectSameChange(
      {Change(p.base.contact.time_to_common_velocity_s, p.with.contact.time_to_common_velocity_s),
       Change(b.base.contact.time_to_common_velocity_s, b.with.contact.time_to_common_velocity_s)},
      0.05, "time to common velocity");
  // Delta-V at common velocity is momentum exchange, which a damper does not change much: both
  // models change it by less than the cross-validation's delta-V tolerance (3 %), together.
  const Changes dv{Change(p.base.target.delta_v_mps, p.with.target.delta_v_mps),
                   Change(b.base.target.delta_v_mps, b.with.target.delta_v_mps)};
  EXPECT_LT(std::abs(dv.planar), 0.03);
  EXPECT_NEAR(dv.scene3d, dv.planar, 0.01) << "target delta-V";
  // The damper acts from first contact: within 2 ms the 3-D contact force is larger than without.
  ASSERT_GT(b.with_run.samples.size(), 3u);
  EXPECT_GT(b.with_run.samples[2].contact.normal_force_N,
            1.5 * b.base_run.samples[2].contact.normal_force_N);
}

TEST(Scene3dEffectsTest, RollingResistanceChangesTheResultAsInThePlanarModel) {
  const double c_rr = 0.015;
  const std::vector<std::string> effect = {"effects.rolling_resistance_c_rr=0.015"};
  const EffectRuns p = RunBoth(ModelKind::kSpring, effect);
  const EffectRuns b = RunBoth(ModelKind::kScene3d, effect);
  ExpectSameChange({Change(p.base.target.delta_v_mps, p.with.target.delta_v_mps),
                    Change(b.base.target.delta_v_mps, b.with.target.delta_v_mps)},
                   0.05, "target delta-V");
  ExpectSameChange({Change(p.base.bullet.delta_v_mps, p.with.bullet.delta_v_mps),
                    Change(b.base.bullet.delta_v_mps, b.with.bullet.delta_v_mps)},
                   0.05, "bullet delta-V");
  ExpectSameChange({Change(p.base.target.peak_ax_mps2, p.with.target.peak_ax_mps2),
                    Change(b.base.target.peak_ax_mps2, b.with.target.peak_ax_mps2)},
                   0.05, "peak target a_x");
  // Before the contact pushes hard, the rolling bullet decelerates at c_rr*g more than without
  // (the wheels' loads sum to its weight), within 5 %: the recorder's central differences.
  const std::size_t i = 5;  // 5 ms
  EXPECT_NEAR(b.with_run.samples[i].bullet.ax_mps2 - b.base_run.samples[i].bullet.ax_mps2,
              -c_rr * core::units::kG_mps2, 0.05 * c_rr * core::units::kG_mps2);
}

TEST(Scene3dEffectsTest, ProgressiveStiffnessStiffensTheContactAsInThePlanarModel) {
  const std::vector<std::string> effect = {"effects.progressive_stiffness_N_per_m2=1e6"};
  const EffectRuns p = RunBoth(ModelKind::kSpring, effect);
  const EffectRuns b = RunBoth(ModelKind::kScene3d, effect);
  ExpectSameChange({Change(p.base_run.key.peak_overlap_m, p.with_run.key.peak_overlap_m),
                    Change(b.base_run.key.peak_overlap_m, b.with_run.key.peak_overlap_m)},
                   0.02, "peak overlap");
  ExpectSameChange({Change(p.base_run.key.peak_normal_force_N, p.with_run.key.peak_normal_force_N),
                    Change(b.base_run.key.peak_normal_force_N, b.with_run.key.peak_normal_force_N)},
                   0.02, "peak normal force");
}

TEST(Scene3dEffectsTest, HysteresisOpensTheContactAtThePermanentSet) {
  const double ku_over_k = 4.0;
  const core::Scenario s = LoadTest("O3", {"effects.ku_over_k=4"});
  const core::Trajectory t = models::Run(s, ModelKind::kScene3d);
  ASSERT_TRUE(t.key.separated);
  // Where the contact opens by unloading, the overlap is near the permanent set
  // d_max*(1 - k/k_u) of the linear law, not zero (half of it at least, as in the planar test).
  double overlap_at_open_m = -1.0;
  for (std::size_t i = 1; i < t.samples.size(); ++i) {
    if (t.samples[i - 1].contact.state != core::ContactState::kOpen &&
        t.samples[i].contact.state == core::ContactState::kOpen) {
      overlap_at_open_m = t.samples[i - 1].contact.overlap_m;
      break;
    }
  }
  EXPECT_GT(overlap_at_open_m, 0.5 * (1.0 - 1.0 / ku_over_k) * t.key.peak_overlap_m);
}

}  // namespace
}  // namespace sideswipe::scenes
