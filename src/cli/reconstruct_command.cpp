// The reconstruct subcommand (see reconstruct_command.h). Inputs are validated before any file is
// written.
#include "cli/reconstruct_command.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "cli/output_request.h"
#include "cli/progress_bar.h"
#include "cli/scene_run.h"
#include "cli/study_provenance.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "core/scene_schema.h"
#include "core/uncertainty_section.h"
#include "core/units.h"
#include "models/model_kind.h"
#include "models/model_run.h"
#include "report/posterior_tables.h"
#include "report/reconstruction_tables.h"
#include "report/study_plots.h"
#include "studies/damage_match.h"
#include "studies/posterior.h"
#include "studies/reconstruction.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::cli {
namespace {

/// Parses a number of `flag`.
double ParseNumber(const std::string& text, const std::string& flag) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw core::InputError(flag, "\"" + text + "\"", "a number");
}

/// Parses "lo:hi" (or a single value, lo = hi) of `flag`.
std::pair<double, double> ParseInterval(const std::string& text, const std::string& flag) {
  const std::size_t colon = text.find(':');
  const std::string lo_text = text.substr(0, colon);
  const std::string hi_text = colon == std::string::npos ? lo_text : text.substr(colon + 1);
  try {
    std::size_t used_lo = 0, used_hi = 0;
    const double lo = std::stod(lo_text, &used_lo);
    const double hi = std::stod(hi_text, &used_hi);
    if (used_lo == lo_text.size() && used_hi == hi_text.size() && lo <= hi) return {lo, hi};
  } catch (const std::exception&) {
  }
  throw core::InputError(flag, "\"" + text + "\"", "lo:hi with lo <= hi, e.g. 10:20");
}

/// The ranges the flags give, replacing the scene's [uncertainty] for those inputs.
studies::RangeOverrides FlagRanges(const ReconstructCommandOptions& o) {
  using Form = core::UncertainRange::Form;
  studies::RangeOverrides ranges;
  auto add = [&ranges](const std::string& key, Form form, double a, double b,
                       const std::string& flag) {
    ranges.insert(core::MakeUncertainRange(key, form, a, b, flag));
  };
  auto interval = [&](const std::string& text, const std::string& key, const std::string& flag) {
    if (text.empty()) return;
    const auto [lo, hi] = ParseInterval(text, flag);
    add(key, Form::kInterval, lo, hi, flag);
  };
  auto each = [&](const std::string& text, std::initializer_list<const char*> keys, Form form,
                  const std::string& flag) {
    if (text.empty()) return;
    const double value = ParseNumber(text, flag);
    for (const char* key : keys) add(key, form, value, value, flag);
  };
  interval(o.k_lbf_per_in, "contact.stiffness_lbf_per_in", "--k-lbf-per-in");
  interval(o.angle_deg, "impact.approach_angle_deg", "--angle-deg");
  interval(o.patch_width_m, "measured.patch_width_m", "--patch-width-m");
  each(o.mu_slide_half_range, {"contact.mu_slide"}, Form::kPlusMinus, "--mu-slide-half-range");
  each(o.mu_tire_half_range, {"tires.mu"}, Form::kPlusMinus, "--mu-tire-half-range");
  each(o.mass_fraction, {"bullet.mass_kg", "target.mass_kg"}, Form::kFraction, "--mass-fraction");
  each(o.yaw_inertia_fraction, {"bullet.yaw_inertia_kgm2", "target.yaw_inertia_kgm2"},
       Form::kFraction, "--yaw-inertia-fraction");
  each(o.contact_half_range_m, {"impact.contact_point_x_m"}, Form::kPlusMinus,
       "--contact-half-range-m");
  return ranges;
}

/// Samples when --samples is not given: fewer with the 3-D scene, whose runs cost about 0.1 s.
constexpr int kDefaultSamples = 1000;
constexpr int kDefaultSamplesScene3d = 200;

/// Smallest effective sample size accepted by default, and its share of the samples at most.
constexpr double kDefaultMinEss = 30.0;
constexpr double kMaxDefaultEssShare = 0.5;

/// Writes the outputs both methods share and prints the summary.
void WriteOutputs(core::OutputFolder& folder, const core::Scenario& scenario,
                  const std::string& markdown, const std::string& csv,
                  std::vector<std::pair<std::string, std::string>> provenance,
                  const std::optional<std::string>& plot_error, int evaluations) {
  const std::filesystem::path& stage = folder.staging();
  core::WriteFileAtomically(stage / "reconstruction.md",
                            "# Reconstruction of " + scenario.id + "\n\n" + markdown);
  core::WriteFileAtomically(stage / "samples.csv", csv);
  WriteStudyProvenance(stage, "reconstruct", scenario, provenance);
  folder.Commit();
  const std::filesystem::path& dir = folder.destination();
  std::cout << markdown;
  std::cout << Format("(test's own closing speed %.2f km/h; %d simulations)\n",
                      scenario.impact.approach_speed_mps / core::units::kKph_mps, evaluations);
  std::cout << "wrote " << (dir / "reconstruction.md").string() << ", "
            << (dir / "samples.csv").string();
  if (plot_error) {
    std::cout << "\n";
    std::cerr << "sideswipe: warning: " << *plot_error << "\n";
  } else {
    std::cout << ", " << (dir / "closing_speed_histogram.png").string() << "\n";
  }
}

}  // namespace

int RunReconstruct(const ReconstructCommandOptions& options) {
  using core::units::kKph_mps;
  const models::ModelKind model = models::ParseModelKind(options.model, "--model");
  studies::RequireDamageMeasure(model, "reconstruct");
  const bool pushforward = options.method == "pushforward";
  const studies::PosteriorMethod method =
      pushforward ? studies::PosteriorMethod::kAuto
                  : studies::ParsePosteriorMethod(options.method, "--method");
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  studies::ReconstructOptions o;
  o.solve.model = model;
  o.samples = options.samples != kSamplesUnset       ? options.samples
              : model == models::ModelKind::kScene3d ? kDefaultSamplesScene3d
                                                     : kDefaultSamples;
  o.seed = options.seed;
  o.threads = options.threads;
  o.ranges = FlagRanges(options);
  o.Validate();
  studies::PosteriorOptions po;
  po.samples = o.samples;
  po.seed = o.seed;
  po.threads = o.threads;
  po.ranges = o.ranges;
  po.solve = o.solve;
  po.method = method;
  po.min_effective_samples = options.min_ess > 0.0
                                 ? options.min_ess
                                 : std::min(kDefaultMinEss, kMaxDefaultEssShare * o.samples);
  if (!pushforward) po.Validate();
  po.evidence = studies::EvidenceOf(scenario);
  if (!options.speed_prior_kph.empty()) {
    const auto [lo, hi] = ParseInterval(options.speed_prior_kph, "--speed-prior-kph");
    // As the case file's approach_speed_prior_kph: from 0 up to the fastest approach speed a scene
    // may state (the schema's bound of impact.approach_speed, docs/input-bounds.md).
    const double fastest_kph = core::MatchKey("impact", "approach_speed_kph").spec->hi / kKph_mps;
    if (!(lo >= 0.0) || !(hi > lo) || !(hi <= fastest_kph)) {
      throw core::InputError("--speed-prior-kph", "\"" + options.speed_prior_kph + "\"",
                             "lo:hi with 0 <= lo < hi <= " + Format("%g", fastest_kph) + " [km/h]");
    }
    po.evidence->approach_speed_prior_mps = std::array<double, 2>{lo * kKph_mps, hi * kKph_mps};
    po.evidence->prior_written = "--speed-prior-kph " + options.speed_prior_kph;
  }
  models::RequireCanRun(scenario, model);
  // Every range is checked against the model before any run.
  studies::StudyInputs(scenario, o.ranges, model, "reconstruct");
  if (pushforward && !scenario.measured.damage_length_m) {
    throw core::InputError(scenario.source_file + ": measured.damage_length", "nothing",
                           "the measured damage length, the evidence `reconstruct` matches");
  }
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id / "reconstruct"
                                        : std::filesystem::path(options.out_dir);
  core::OutputFolder folder(
      dir, OutputRequestFor("reconstruct", options.force, ScenarioInputs(scenario)));

  ProgressBar bar("reconstruct " + scenario.id);
  const auto progress = [&bar](int done, int total) { bar.Update(done, total); };
  std::vector<std::pair<std::string, std::string>> provenance = {
      {"model", JsonString(models::ModelName(model))},
      {"samples", std::to_string(o.samples)},
      {"seed", std::to_string(o.seed)},
      {"threads", std::to_string(o.threads)}};
  if (pushforward) {
    o.progress = progress;
    const studies::ReconstructResult r = studies::Reconstruct(scenario, o);
    bar.Finish();
    provenance.push_back({"method", JsonString("pushforward")});
    for (const studies::StudyInput& input : r.inputs) {
      provenance.push_back({"range " + input.path,
                            JsonString(input.range.written + " (" + input.range.origin + ")")});
    }
    const auto plot_error =
        report::PlotReconstructionHistogram(folder.staging(), "closing_speed_histogram", r);
    WriteOutputs(folder, scenario, report::ReconstructMarkdown(r), report::ReconstructSamplesCsv(r),
                 provenance, plot_error, r.evaluations);
    return 0;
  }
  po.progress = progress;
  const studies::PosteriorResult r = studies::ReconstructPosterior(scenario, po);
  bar.Finish();
  provenance.push_back({"method", JsonString(studies::PosteriorMethodName(r.options.method))});
  provenance.push_back({"min_effective_samples", Format("%g", po.min_effective_samples)});
  provenance.push_back({"effective_samples", Format("%.6g", r.effective_samples)});
  provenance.push_back(
      {"prior approach speed",
       JsonString(Format("uniform %.6g-%.6g m/s", r.prior_mps[0], r.prior_mps[1]))});
  for (std::size_t i = 0; i < core::kEvidenceKinds; ++i) {
    const auto kind = static_cast<core::EvidenceKind>(i);
    if (const auto& item = r.evidence[kind]) {
      provenance.push_back({"evidence " + std::string(core::EvidenceName(kind)),
                            JsonString(item->written + " (" + item->origin + ")")});
    }
  }
  for (const studies::StudyInput& input : r.inputs) {
    provenance.push_back(
        {"range " + input.path, JsonString(input.range.written + " (" + input.range.origin + ")")});
  }
  const auto plot_error =
      report::PlotPosteriorHistogram(folder.staging(), "closing_speed_histogram", r);
  WriteOutputs(folder, scenario, report::PosteriorMarkdown(r), report::PosteriorSamplesCsv(r),
               provenance, plot_error, r.evaluations);
  return 0;
}

}  // namespace sideswipe::cli
