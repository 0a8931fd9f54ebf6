// Calibration report section (see calibration_section.h).
#include "report/calibration_section.h"

#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {

using core::Format;
using core::units::kKph_mps;

std::string CalibrationSectionMarkdown(const std::vector<studies::CalibrationResult>& results) {
  std::string md = "## Do the reconstruction's 90 % intervals hold 90 %?\n\n";
  if (results.empty()) return md + "No calibration ran.\n\n";
  const studies::CalibrationResult& cal = results.front();
  const studies::CalibrationOptions& o = cal.options;
  md += Format(
      "`reconstruct` reports a posterior (docs/reconstruction.md): a uniform prior on the approach "
      "speed, the inputs drawn from their [uncertainty] distributions, and each evidence item a "
      "likelihood; each sample's speed is solved from its noisy damage length and weighted by the "
      "prior density over |d damage / d speed|. A simulation-based calibration checks the promise "
      "on %s: %d cases draw a true approach speed uniform in %.1f-%.1f km/h and the inputs from "
      "the same distributions, measure the truth's damage length with a %.0f mm normal noise, and "
      "reconstruct the closing speed from that damage alone (%d samples each, seed %llu). The "
      "first row is calibrated (the truth is the spring model itself); the others take the truth "
      "from a model the reconstruction does not have, so they show what an unmodelled effect does "
      "to the interval.\n\n",
      cal.scene_id.c_str(), static_cast<int>(cal.cases.size()), o.prior_lo_mps / kKph_mps,
      o.prior_hi_mps / kKph_mps, o.damage_sd_m * 1000.0, o.samples_per_case,
      static_cast<unsigned long long>(o.seed));
  md += studies::CalibrationMarkdown(results);
  md += Format(
      "\nThe binomial band is where a calibrated count falls 95 %% of the time; a count inside it "
      "is as good as nominal at this number of cases. The report's sets are small to keep "
      "`reproduce` quick; tests/studies/calibration_slow_test.cpp checks 200 calibrated cases "
      "(172-188 must hold the truth, misses balanced). The calibrated median width, %.2f km/h, is "
      "what the damage length alone allows under these ranges.\n\n",
      cal.median_width_mps / kKph_mps);
  return md;
}

void AppendCalibrationSection(const ReportInput& input, std::string& markdown) {
  const studies::ReproductionResults& r = input.studies();
  if (r.calibration.empty() && r.calibration_error.empty()) return;
  if (r.calibration.empty()) {
    markdown += "## Do the reconstruction's 90 % intervals hold 90 %?\n\nThe calibration failed: " +
                r.calibration_error + "\n\n";
    return;
  }
  markdown += CalibrationSectionMarkdown(r.calibration);
}

}  // namespace sideswipe::report
