// Proof of the discrepancy workflow on data from the Bullet 3-D scene in suspension mode (issue 7):
// the bodies roll on their suspensions, which the planar base model lacks; the lumped lateral
// compliance of body on wheels is the sprung_mass_compliance effect. The Bullet run is made
// measured-like (noise, offsets, the 40 Hz filter, pre-contact samples) and diagnosed against
// the planar base model; the test requires sprung_mass_compliance to be named, or, if another
// effect wins, its evidence to be stronger (lower BIC) than sprung_mass_compliance's own fit.
#include <gtest/gtest.h>

#include <iostream>

#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/synthetic_data.h"
#include "scenes/scene3d_model.h"

namespace sideswipe::diagnose {
namespace {

TEST(BulletSuspension, DiagnosedAgainstPlanarBase) {
  MeasuredCase measured;
  measured.scenario = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O4.toml",
                                         {"scene3d.mode=\"suspension\""});
  const core::Trajectory bullet = scenes::SimulateScene3d(measured.scenario);
  SynthOptions o;
  o.seed = 71;
  measured.series = core::ParseMeasuredCsv(
      MeasuredCsvFromTrajectory(bullet, measured.scenario, o, "Bullet suspension"), "bullet.csv");
  const DiagnosisResult r = Diagnose(measured);
  std::cout << "Bullet suspension O4: effect " << r.effect << ", gap " << r.gap_before << " -> "
            << r.gap_after << ", " << r.seconds << " s\n";
  ASSERT_NE(r.effect, "none");
  EXPECT_LT(r.gap_after, r.gap_before);
  if (r.effect != "sprung_mass_compliance") {
    double sprung_bic = 0.0, winner_bic = 0.0;
    for (const Candidate& c : r.candidates) {
      if (c.round != 1) continue;
      if (c.effect == "sprung_mass_compliance") sprung_bic = c.delta_bic;
      if (c.effect == r.effect) winner_bic = c.delta_bic;
    }
    EXPECT_LT(winner_bic, sprung_bic) << "the report must show why " << r.effect << " wins";
  }
}

}  // namespace
}  // namespace sideswipe::diagnose
