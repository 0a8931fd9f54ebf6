// Proof of the discrepancy workflow on data from the 3-D scene in suspension mode (issue 7): the
// bodies roll on their suspensions, which the planar base model lacks, and the planar body_roll
// effect (docs/body-roll.md) adds that roll to the plane. The scene3d run of O4 is made
// measured-like (noise, offsets, the 40 Hz filter, pre-contact samples) and diagnosed against the
// planar base model. The test requires the known outcome: body_roll is the effect named, its
// fitted roll frequency fr_hz lies in the 1-3 Hz of a car's body modes (the scene's own ride
// frequency is 1.5 Hz), and it takes a fifth or more off the gap (this test's run: 0.136 ->
// 0.098; results/REPORT.md's: 0.150 -> 0.097).
#include <gtest/gtest.h>

#include <iostream>

#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/synthetic_data.h"
#include "models/model_run.h"

namespace sideswipe::diagnose {
namespace {

/// Body frequencies on the wheels of passenger cars [Hz] (docs/measured-data.md: typ. 1-3).
constexpr double kBodyModeLow_hz = 1.0;
constexpr double kBodyModeHigh_hz = 3.0;
/// Share of the gap that the named effect must remove at least [-] (this test's run: 28 %).
constexpr double kGapShare = 0.20;

TEST(BulletSuspension, DiagnosedAgainstPlanarBaseNamesBodyRollAtACarsBodyFrequency) {
  MeasuredCase measured;
  measured.scenario = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O4.toml",
                                         {"scene3d.mode=\"suspension\""});
  const core::Trajectory scene3d = models::Run(measured.scenario, models::ModelKind::kScene3d);
  SynthOptions o;
  o.seed = 71;
  measured.series = core::ParseMeasuredCsv(
      MeasuredCsvFromTrajectory(scene3d, measured.scenario, o, "scene3d suspension"),
      "scene3d.csv");
  const DiagnosisResult r = Diagnose(measured);
  std::cout << "scene3d suspension O4: effect " << r.effect << ", gap " << r.gap_before << " -> "
            << r.gap_after << ", " << r.seconds << " s\n";
  ASSERT_EQ(r.effect, "body_roll");
  double fr_hz = 0.0;
  for (const auto& [name, value] : r.parameters) {
    if (name == "fr_hz") fr_hz = value;
  }
  EXPECT_GE(fr_hz, kBodyModeLow_hz);
  EXPECT_LE(fr_hz, kBodyModeHigh_hz);
  EXPECT_LT(r.gap_after, (1.0 - kGapShare) * r.gap_before);
}

}  // namespace
}  // namespace sideswipe::diagnose
