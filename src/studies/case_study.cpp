// The case study (see case_study.h).
#include "studies/case_study.h"

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/text_format.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/damage_match.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::studies {
namespace {

using core::units::kG_mps2;
using core::units::kKph_mps;

/// Sample `s`'s value of input `path` [SI].
double SampleValue(const ReconstructSample& s, const std::string& path) {
  if (path == "contact.stiffness") return s.k_N_per_m;
  if (path == "impact.approach_angle") return s.angle_rad;
  if (path == "contact.mu_slide") return s.mu_slide;
  if (path == "tires.mu") return s.mu_tire;
  if (path == "bullet.mass") return s.bullet_mass_kg;
  if (path == "target.mass") return s.target_mass_kg;
  if (path == "bullet.yaw_inertia") return s.bullet_yaw_inertia_kgm2;
  if (path == "target.yaw_inertia") return s.target_yaw_inertia_kgm2;
  if (path == "impact.contact_point_x") return s.contact_point_x_m;
  if (path == "measured.patch_width") return s.patch_width_m;
  throw core::ModelError("case study: the reconstruction drew an input it does not record: " +
                         path);
}

/// The solved sample whose closing speed is nearest the median; -1 when none is solved.
int MedianSample(const ReconstructResult& r) {
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const ReconstructSample& s = r.samples[i];
    if (!s.solved) continue;
    const double gap = std::abs(s.closing_speed_mps - r.closing_speed_mps.p50);
    if (gap < best_gap) {
      best_gap = gap;
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// The speed solve of a case: both cars may move (an overtaking sideswipe), so the striking car's
/// speed is searched from the struck car's speed (plus the usual 0.5 km/h) up to it plus the
/// largest closing speed the models stand behind.
SpeedSolveOptions CaseSolve(const core::Scenario& scenario, models::ModelKind model) {
  SpeedSolveOptions solve;
  solve.model = model;
  const double v_target_mps = scenario.impact.target_speed_mps;
  solve.speed_min_mps += v_target_mps;
  solve.speed_max_mps = v_target_mps + core::kMaxClosingSpeed_mps;
  return solve;
}

/// The speed `model` needs to reproduce the damage at `median`'s inputs, and its run there.
ModelAnswer AnswerOf(const core::Scenario& median, models::ModelKind model) {
  ModelAnswer a;
  a.model = model;
  try {
    models::RequireCanRun(median, model);
    const SpeedSolveOptions solve = CaseSolve(median, model);
    core::Trajectory scratch;
    a.speed = SolveSpeedForSlidingDistance(median, MeasuredDamage_m(median, model), solve, scratch,
                                           median.impact.approach_speed_mps);
    if (!a.speed.solved) {
      a.note = a.speed.note.empty() ? "no speed in the searched range" : a.speed.note;
      return a;
    }
    core::Scenario at = median;
    at.impact.approach_speed_mps = a.speed.approach_speed_mps;
    a.summary = RunScene(at, model).summary;
    a.ran = true;
  } catch (const core::InputError& e) {
    a.note = std::string("refused: ") + e.what();
  } catch (const core::ModelError& e) {
    a.note = std::string("could not finish: ") + e.what();
  }
  return a;
}

EvidenceCheck Check(const std::string& name, const std::string& unit, double measured,
                    const Percentiles& model, double scale) {
  EvidenceCheck c;
  c.name = name;
  c.unit = unit;
  c.measured = measured;
  if (std::isnan(model.p50)) {
    c.verdict = "no solved sample";
    return c;
  }
  c.model = Percentiles{model.p5 / scale, model.p50 / scale, model.p95 / scale};
  c.verdict = measured < c.model->p5 ? "below" : measured > c.model->p95 ? "above" : "inside";
  return c;
}

}  // namespace

core::Scenario SampleScenario(const core::Scenario& scenario, const ReconstructResult& result,
                              const ReconstructSample& s) {
  core::Scenario out = scenario;
  for (const StudyInput& input : result.inputs) {
    SetInput(out, input.path, SampleValue(s, input.path));
  }
  if (s.solved) out.impact.approach_speed_mps = s.approach_speed_mps;
  return out;
}

CaseStudy RunCaseStudy(const core::Scenario& scenario, const CaseOptions& options) {
  auto step = [&options](const std::string& what) {
    if (options.step) options.step(what);
  };
  CaseStudy c;
  c.scenario = scenario;

  step("reconstruction");
  ReconstructOptions ro;
  ro.samples = options.samples;
  ro.seed = options.seed;
  ro.threads = options.threads;
  ro.progress = options.progress;
  ro.solve = CaseSolve(scenario, models::ModelKind::kSpring);
  c.reconstruction = Reconstruct(scenario, ro);
  const ReconstructResult& r = c.reconstruction;
  if (r.solved == 0) {
    c.no_solution = core::Format(
        "no approach speed of the striking car in %.1f-%.0f km/h reproduces %.2f m of damage "
        "with these inputs (0 of %d samples solved)",
        ro.solve.speed_min_mps / kKph_mps, ro.solve.speed_max_mps / kKph_mps, r.damage_length_m,
        static_cast<int>(r.samples.size()));
  }

  const core::MeasuredValues& m = scenario.measured;
  EvidenceCheck damage;
  damage.name = "damage length";
  damage.unit = "m";
  damage.measured = r.damage_length_m;
  damage.matched = true;
  damage.verdict = r.solved > 0 ? "matched" : "not reproduced";
  c.evidence.push_back(damage);
  if (m.delta_v_mps) {
    c.evidence.push_back(
        Check("target delta-V", "km/h", *m.delta_v_mps / kKph_mps, r.target_delta_v_mps, kKph_mps));
  }
  if (m.peak_ax_g) {
    c.evidence.push_back(
        Check("target peak a_x", "g", *m.peak_ax_g, r.peak_target_ax_mps2, kG_mps2));
  }

  c.braking_note =
      "the braking question is not computed: this build's case file has no driver inputs "
      "(the target's braking is an input here, [effects] braked_target_mu)";

  c.median_sample = MedianSample(r);
  if (c.median_sample < 0) {
    c.sensitivity_note = "no median case: " + c.no_solution;
    return c;
  }
  const core::Scenario median =
      SampleScenario(scenario, r, r.samples[static_cast<std::size_t>(c.median_sample)]);
  step("median case");
  c.median = RunScene(median, models::ModelKind::kSpring);

  step("sensitivity");
  try {
    c.sensitivity = RunSensitivity(median, models::ModelKind::kSpring);
  } catch (const core::InputError& e) {
    c.sensitivity_note = e.what();
  } catch (const core::ModelError& e) {
    c.sensitivity_note = e.what();
  }

  step("model answers");
  c.models.push_back(AnswerOf(median, models::ModelKind::kSpring));
  if (options.other_models) {
    c.models.push_back(AnswerOf(median, models::ModelKind::kSmac));
    c.models.push_back(AnswerOf(median, models::ModelKind::kScene3d));
  }
  return c;
}

}  // namespace sideswipe::studies
