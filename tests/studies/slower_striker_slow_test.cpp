// Verifies the posterior on the slower-striker lane change (data/cases/slower_striker_f150_corolla
// .toml; issue 25): there the damage shrinks as the striking car's speed rises, so the monotone
// root solve finds no speed at all, while the case's posterior (quadrature on a speed scan) gives
// a 90 % interval of the striking car's speed that holds the speed at which the model run at the
// case's own inputs, as `simulate` runs it, reproduces the measured damage.
#include <gtest/gtest.h>

#include <string>

#include "core/scenario_loader.h"
#include "core/trajectory.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/case_study.h"
#include "studies/damage_match.h"
#include "studies/posterior.h"

namespace sideswipe::studies {
namespace {

using core::EvidenceKind;
using core::units::kKph_mps;

/// Draws of the case's posterior: its 90 % interval is about 1 km/h wide, and 100 draws place its
/// ends to about 0.2 km/h, well inside the margin this test leaves.
constexpr int kSamples = 100;
/// The speed that reproduces the damage at the case's inputs is found to this width [m/s].
constexpr double kRootWidth_mps = 0.01 * kKph_mps;

/// The damage (sliding distance + the measured patch width) of `scene` at speed `v_mps` [m].
double DamageAt_m(core::Scenario scene, double v_mps, double patch_m) {
  scene.impact.approach_speed_mps = v_mps;
  core::Trajectory scratch;
  return SimulateDamage_m(scene, models::ModelKind::kSpring, scratch) + patch_m;
}

TEST(SlowerStriker, TheCaseIntervalHoldsTheSpeedTheModelConfirms) {
  const core::Scenario lane = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) +
                                                 "/data/cases/slower_striker_f150_corolla.toml");
  const double damage_m = lane.evidence[EvidenceKind::kDamageLength]->value;
  const double patch_m = lane.evidence[EvidenceKind::kPatchWidth]->value;
  // The damage falls as the striker's speed rises across 40-50 km/h: bisect on its sign there.
  double lo_mps = 40.0 * kKph_mps, hi_mps = 50.0 * kKph_mps;
  ASSERT_GT(DamageAt_m(lane, lo_mps, patch_m), damage_m);
  ASSERT_LT(DamageAt_m(lane, hi_mps, patch_m), damage_m);
  while (hi_mps - lo_mps > kRootWidth_mps) {
    const double mid_mps = 0.5 * (lo_mps + hi_mps);
    (DamageAt_m(lane, mid_mps, patch_m) > damage_m ? lo_mps : hi_mps) = mid_mps;
  }
  const double confirmed_mps = 0.5 * (lo_mps + hi_mps);
  EXPECT_LT(confirmed_mps, lane.impact.target_speed_mps) << "a slower striker";

  // The monotone root solve assumes the damage grows with speed: no draw gives it a root.
  PosteriorOptions root;
  root.samples = 20;
  root.min_effective_samples = 1.0;
  root.method = PosteriorMethod::kRootSolve;
  EXPECT_THROW(ReconstructPosterior(lane, root), NoPosteriorSolution);

  CaseOptions options;
  options.samples = kSamples;
  options.other_models = false;
  const CaseStudy c = RunCaseStudy(lane, options);
  ASSERT_TRUE(c.no_solution.empty()) << c.no_solution;
  const PosteriorResult& r = c.reconstruction;
  EXPECT_EQ(r.options.method, PosteriorMethod::kSpeedScan);
  EXPECT_LE(r.bullet_speed_mps.p5, confirmed_mps + kRootWidth_mps)
      << r.bullet_speed_mps.p5 / kKph_mps << " vs " << confirmed_mps / kKph_mps << " km/h";
  EXPECT_GE(r.bullet_speed_mps.p95, confirmed_mps - kRootWidth_mps)
      << r.bullet_speed_mps.p95 / kKph_mps << " vs " << confirmed_mps / kKph_mps << " km/h";
  EXPECT_TRUE(c.prior_excludes.empty()) << "the case's prior holds both a slower and a faster "
                                           "striker";
  EXPECT_TRUE(r.half_resolution.ran);
}

}  // namespace
}  // namespace sideswipe::studies
