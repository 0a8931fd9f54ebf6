// Verifies rest positions as [evidence] at road speed (docs/reconstruction.md "Evidence",
// docs/model.md "Run to rest"): on the lane-change example case, evidence made from a run at a
// known approach speed (66 km/h, not the case's own 62) with the case's nominal inputs - its
// damage length and both cars' rest positions - gives a posterior whose 90 % interval of the
// approach speed holds the known speed, and the rest positions narrow that interval against the
// damage length alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/scenario_loader.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/posterior.h"

namespace sideswipe::studies {
namespace {

using core::EvidenceItem;
using core::EvidenceKind;
using core::EvidenceSpread;
using core::units::kKph_mps;

constexpr double kKnownSpeed_mps = 66.0 * kKph_mps;
constexpr int kSamples = 400;  // effective sample size about 50 on this case (1.7 s)

EvidenceItem Item(double value, double sd) {
  EvidenceItem item;
  item.value = value;
  item.spread = sd;
  item.form = EvidenceSpread::kStandardDeviation;
  item.origin = "test";
  item.written = "synthetic item";
  return item;
}

/// The 5 % and 95 % weighted percentiles of the approach speed [m/s].
std::array<double, 2> SpeedInterval(const PosteriorResult& r) {
  std::vector<double> speed, weight;
  for (const PosteriorSample& s : r.samples) {
    speed.push_back(s.run.approach_speed_mps);
    weight.push_back(s.weight);
  }
  return {WeightedPercentile(speed, weight, 0.05), WeightedPercentile(speed, weight, 0.95)};
}

TEST(RestEvidence, RestPositionsRecoverAKnownRoadSpeed) {
  const core::Scenario lane = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) +
                                                 "/data/cases/lane_change_f150_corolla.toml");
  core::Scenario truth = lane;
  truth.impact.approach_speed_mps = kKnownSpeed_mps;
  const core::Trajectory run = models::Run(truth, models::ModelKind::kSpring);
  const core::Summary sum = core::Summarize(run, truth);
  ASSERT_TRUE(sum.bullet.rest && sum.target.rest) << sum.end_reason;

  core::EvidenceParams damage_only;
  damage_only[EvidenceKind::kDamageLength] = Item(sum.contact.damage_length_m, 0.03);
  damage_only[EvidenceKind::kPatchWidth] = *lane.evidence[EvidenceKind::kPatchWidth];
  damage_only.approach_speed_prior_mps = lane.evidence.approach_speed_prior_mps;
  core::EvidenceParams with_rest = damage_only;
  with_rest[EvidenceKind::kTargetRestX] = Item(sum.target.rest->x_m, 0.5);
  with_rest[EvidenceKind::kTargetRestY] = Item(sum.target.rest->y_m, 0.5);
  with_rest[EvidenceKind::kBulletRestX] = Item(sum.bullet.rest->x_m, 0.5);
  with_rest[EvidenceKind::kBulletRestY] = Item(sum.bullet.rest->y_m, 0.5);

  PosteriorOptions options;
  options.samples = kSamples;
  options.method = PosteriorMethod::kRootSolve;
  options.evidence = with_rest;
  const std::array<double, 2> rest = SpeedInterval(ReconstructPosterior(lane, options));
  EXPECT_LE(rest[0], kKnownSpeed_mps);
  EXPECT_GE(rest[1], kKnownSpeed_mps);
  options.evidence = damage_only;
  const std::array<double, 2> damage = SpeedInterval(ReconstructPosterior(lane, options));
  EXPECT_LT(rest[1] - rest[0], damage[1] - damage[0]);
}

}  // namespace
}  // namespace sideswipe::studies
