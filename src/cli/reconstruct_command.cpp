// The reconstruct subcommand (see reconstruct_command.h). Inputs are validated before any file is
// written.
#include "cli/reconstruct_command.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/progress_bar.h"
#include "cli/scene_run.h"
#include "cli/study_provenance.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "report/study_plots.h"
#include "studies/reconstruction.h"

namespace sideswipe::cli {
namespace {

/// Parses "lo:hi" (or a single value, lo = hi) of `flag`, scaled by `to_si`.
studies::UniformRange ParseRange(const std::string& text, const std::string& flag, double to_si) {
  const std::size_t colon = text.find(':');
  const std::string lo_text = text.substr(0, colon);
  const std::string hi_text = colon == std::string::npos ? lo_text : text.substr(colon + 1);
  try {
    std::size_t used_lo = 0, used_hi = 0;
    const double lo = std::stod(lo_text, &used_lo);
    const double hi = std::stod(hi_text, &used_hi);
    if (used_lo == lo_text.size() && used_hi == hi_text.size() && lo <= hi) {
      return {lo * to_si, hi * to_si};
    }
  } catch (const std::exception&) {
  }
  throw core::InputError(flag, "\"" + text + "\"", "lo:hi with lo <= hi, e.g. 10:20");
}

}  // namespace

int RunReconstruct(const ReconstructCommandOptions& options) {
  using core::units::kDeg_rad;
  using core::units::kG_mps2;
  using core::units::kKph_mps;
  using core::units::kLbfPerIn_N_per_m;
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  studies::ReconstructOptions o;
  o.samples = options.samples;
  o.seed = options.seed;
  o.threads = options.threads;
  o.angle_rad = ParseRange(options.angle_deg, "--angle-deg", kDeg_rad);
  o.k_N_per_m = ParseRange(options.k_lbf_per_in, "--k-lbf-per-in", kLbfPerIn_N_per_m);
  o.patch_width_m = ParseRange(options.patch_width_m, "--patch-width-m", 1.0);
  o.mu_slide_half_range = options.mu_slide_half_range;
  o.mu_tire_half_range = options.mu_tire_half_range;
  o.mass_fraction = options.mass_fraction;
  o.yaw_inertia_fraction = options.yaw_inertia_fraction;
  o.contact_point_half_range_m = options.contact_half_range_m;
  o.Validate();
  if (!scenario.measured.damage_length_m) {
    throw core::InputError(scenario.source_file + ": measured.damage_length", "nothing",
                           "the measured damage length, the evidence `reconstruct` matches");
  }
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id / "reconstruct"
                                        : std::filesystem::path(options.out_dir);

  ProgressBar bar("reconstruct " + scenario.id);
  o.progress = [&bar](int done, int total) { bar.Update(done, total); };
  const studies::ReconstructResult r = studies::Reconstruct(scenario, o);
  bar.Finish();

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  const std::string markdown = studies::ReconstructMarkdown(r);
  core::WriteFileAtomically(dir / "reconstruction.md",
                            "# Reconstruction of " + scenario.id + "\n\n" + markdown);
  core::WriteFileAtomically(dir / "samples.csv", studies::ReconstructSamplesCsv(r));
  WriteStudyProvenance(dir, "reconstruct", scenario,
                       {{"samples", std::to_string(o.samples)},
                        {"seed", std::to_string(o.seed)},
                        {"threads", std::to_string(o.threads)},
                        {"angle_deg", JsonString(options.angle_deg)},
                        {"k_lbf_per_in", JsonString(options.k_lbf_per_in)},
                        {"patch_width_m", JsonString(options.patch_width_m)},
                        {"mu_slide_half_range", Format("%g", o.mu_slide_half_range)},
                        {"mu_tire_half_range", Format("%g", o.mu_tire_half_range)},
                        {"mass_fraction", Format("%g", o.mass_fraction)},
                        {"yaw_inertia_fraction", Format("%g", o.yaw_inertia_fraction)},
                        {"contact_half_range_m", Format("%g", o.contact_point_half_range_m)}});
  const auto plot_error = report::PlotReconstructionHistogram(dir, "closing_speed_histogram", r);
  std::cout << markdown;
  std::cout << Format("(test's own closing speed %.2f km/h; %d simulations)\n",
                      scenario.impact.approach_speed_mps / kKph_mps, r.evaluations);
  std::cout << "wrote " << (dir / "reconstruction.md").string() << ", "
            << (dir / "samples.csv").string();
  if (plot_error) {
    std::cout << "\n";
    std::cerr << "sideswipe: warning: " << *plot_error << "\n";
  } else {
    std::cout << ", " << (dir / "closing_speed_histogram.png").string() << "\n";
  }
  return 0;
}

}  // namespace sideswipe::cli
