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

using core::EvidenceKind;
using core::EvidenceSpread;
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

/// The weighted sample whose closing speed is nearest the posterior median; -1 when none.
int MedianSample(const PosteriorResult& r) {
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const PosteriorSample& s = r.samples[i];
    if (!(s.weight > 0.0)) continue;
    const double gap = std::abs(s.run.closing_speed_mps - r.closing_speed_mps.p50);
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
  const std::array<double, 2> prior = CaseSpeedPrior_mps(scenario);
  solve.speed_min_mps = prior[0];
  solve.speed_max_mps = prior[1];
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

/// Display name, unit and SI-to-display scale of an evidence item.
struct ItemDisplay {
  const char* name;
  const char* unit;
  double scale;
};

ItemDisplay DisplayOf(EvidenceKind kind) {
  switch (kind) {
    case EvidenceKind::kDamageLength:
      return {"damage length", "m", 1.0};
    case EvidenceKind::kPatchWidth:
      return {"contact-patch width", "m", 1.0};
    case EvidenceKind::kCrushDepth:
      return {"crush depth", "mm", 0.001};  // a crush depth is read to the millimetre
    case EvidenceKind::kTargetDeltaV:
      return {"struck car delta-V", "km/h", kKph_mps};
    case EvidenceKind::kBulletDeltaV:
      return {"striking car delta-V", "km/h", kKph_mps};
    case EvidenceKind::kTargetPeakAx:
      return {"struck car peak |a_x|", "g", kG_mps2};
    case EvidenceKind::kTargetPeakAy:
      return {"struck car peak |a_y|", "g", kG_mps2};
    case EvidenceKind::kBulletPeakAx:
      return {"striking car peak |a_x|", "g", kG_mps2};
    case EvidenceKind::kBulletPeakAy:
      return {"striking car peak |a_y|", "g", kG_mps2};
    case EvidenceKind::kTargetRestX:
      return {"struck car rest x", "m", 1.0};
    case EvidenceKind::kTargetRestY:
      return {"struck car rest y", "m", 1.0};
    case EvidenceKind::kBulletRestX:
      return {"striking car rest x", "m", 1.0};
    case EvidenceKind::kBulletRestY:
      return {"striking car rest y", "m", 1.0};
    case EvidenceKind::kTargetSpeed:
      return {"struck car speed", "km/h", kKph_mps};
    case EvidenceKind::kBulletSpeed:
      return {"striking car speed", "km/h", kKph_mps};
  }
  return {"?", "", 1.0};
}

/// Weighted 5/50/95 % of `value` over the posterior's samples, in the display unit.
template <typename F>
Percentiles PosteriorOf(const PosteriorResult& r, double scale, F value) {
  std::vector<double> values, weights;
  for (const PosteriorSample& s : r.samples) {
    values.push_back(value(s) / scale);
    weights.push_back(s.weight);
  }
  return {WeightedPercentile(values, weights, 0.05), WeightedPercentile(values, weights, 0.50),
          WeightedPercentile(values, weights, 0.95)};
}

/// Where the measured value lies against the posterior's 5-95 % interval; outside it, whether the
/// gap is within the item's own uncertainty (2 sd, or its half range).
std::string Verdict(const EvidenceCheck& c, const Percentiles& p) {
  if (std::isnan(p.p50)) return "no weighted sample";
  if (c.measured >= p.p5 && c.measured <= p.p95) return "inside";
  const std::string side = c.measured < p.p5 ? "below" : "above";
  const double gap = c.measured < p.p5 ? p.p5 - c.measured : c.measured - p.p95;
  if (c.spread_kind == "sd" && gap <= 2.0 * c.spread) return side + ", within 2 sd";
  if (c.spread_kind == "half range" && gap <= c.spread) return side + ", within its half range";
  return side;
}

EvidenceCheck ItemCheck(EvidenceKind kind, const core::EvidenceItem& item) {
  const ItemDisplay d = DisplayOf(kind);
  EvidenceCheck c;
  c.name = d.name;
  c.unit = d.unit;
  c.measured = item.value / d.scale;
  c.spread = item.spread / d.scale;
  c.spread_kind = item.form == EvidenceSpread::kExact               ? "exact"
                  : item.form == EvidenceSpread::kStandardDeviation ? "sd"
                                                                    : "half range";
  return c;
}

/// The crush model's crush depth against the measured one: within 2 sd (or the half range).
std::string CrushVerdict(const EvidenceCheck& c, const ModelAnswer& smac) {
  if (!smac.ran) return "the crush model gave no answer: " + smac.note;
  const double model_mm =
      smac.summary.contact.max_crush_m / DisplayOf(EvidenceKind::kCrushDepth).scale;
  const double band = c.spread_kind == "sd" ? 2.0 * c.spread : c.spread;
  const std::string where = std::abs(model_mm - c.measured) <= band ? "inside"
                            : model_mm < c.measured                 ? "below"
                                                                    : "above";
  return core::Format("crush model %.1f mm at its speed: %s", model_mm, where.c_str()) +
         (c.spread_kind == "sd" ? " (2 sd)" : "");
}

/// The plain answer when no sample reproduces the evidence.
std::string NoSolutionText(const core::Scenario& s, const std::array<double, 2>& prior_mps,
                           double damage_m, int samples, const std::string& under) {
  const double v_target_mps = s.impact.target_speed_mps;
  std::string range =
      v_target_mps == 0.0
          ? core::Format("no closing speed in %.1f-%.0f km/h", prior_mps[0] / kKph_mps,
                         prior_mps[1] / kKph_mps)
          : core::Format(
                "no approach speed of the striking car in %.1f-%.0f km/h (the struck car "
                "at %.0f km/h)",
                prior_mps[0] / kKph_mps, prior_mps[1] / kKph_mps, v_target_mps / kKph_mps);
  return range + core::Format(" reproduces %.2f m of damage with these inputs", damage_m) + under +
         core::Format(" (0 of %d samples)", samples);
}

struct Attempt {
  bool solved = false;
  std::string note;
  PosteriorResult result;
};

Attempt Reconstruct(const core::Scenario& scenario, const PosteriorOptions& options) {
  Attempt a;
  try {
    a.result = ReconstructPosterior(scenario, options);
    a.solved = true;
  } catch (const NoPosteriorSolution&) {
    a.note = "no sample reproduces the evidence";
  } catch (const RunFailure&) {
    throw;  // the computation failed, not the evidence: the case exits 3 (posterior.h)
  } catch (const core::ModelError& e) {
    a.note = e.what();
  }
  return a;
}

}  // namespace

std::array<double, 2> CaseSpeedPrior_mps(const core::Scenario& scenario) {
  if (scenario.evidence.approach_speed_prior_mps)
    return *scenario.evidence.approach_speed_prior_mps;
  const SpeedSolveOptions defaults;
  const double v_target_mps = scenario.impact.target_speed_mps;
  return {v_target_mps + defaults.speed_min_mps, v_target_mps + core::kMaxClosingSpeed_mps};
}

std::string PriorExclusion(const std::array<double, 2>& prior_mps, double target_speed_mps,
                           bool default_prior) {
  if (!(target_speed_mps > 0.0)) return "";
  const std::string range =
      core::Format("%.1f to %.1f km/h", prior_mps[0] / kKph_mps, prior_mps[1] / kKph_mps);
  const std::string whose = default_prior ? "the case default, " : "";
  const std::string target = core::Format("%.1f km/h", target_speed_mps / kKph_mps);
  if (prior_mps[0] >= target_speed_mps) {
    return "The prior on the striking car's speed (" + whose + range +
           ") lies above the struck car's " + target +
           ": it rules out a slower striker merging beside the struck car; state "
           "approach_speed_prior_kph in [evidence] to include one";
  }
  if (prior_mps[1] <= target_speed_mps) {
    return "The prior on the striking car's speed (" + whose + range +
           ") lies below the struck car's " + target +
           ": it rules out a striker faster than the struck car; state approach_speed_prior_kph "
           "in [evidence] to include one";
  }
  return "";
}

std::string BayesFactorWords(double k) {
  if (k < 3.0) return "not worth more than a bare mention";
  if (k < 20.0) return "positive";
  if (k < 150.0) return "strong";
  return "very strong";
}

core::Scenario SampleScenario(const core::Scenario& scenario, const PosteriorResult& result,
                              const PosteriorSample& s) {
  core::Scenario out = scenario;
  for (const StudyInput& input : result.inputs) {
    SetInput(out, input.path, SampleValue(s.run, input.path));
  }
  if (s.run.solved) out.impact.approach_speed_mps = s.run.approach_speed_mps;
  return out;
}

CaseStudy RunCaseStudy(const core::Scenario& scenario, const CaseOptions& options) {
  auto step = [&options](const std::string& what) {
    if (options.step) options.step(what);
  };
  CaseStudy c;
  c.evidence = EvidenceOf(scenario);
  const core::EvidenceItem& damage = *c.evidence[EvidenceKind::kDamageLength];
  // The damage length the studies after the posterior match (sensitivity, the other models).
  core::Scenario base = scenario;
  base.measured.damage_length_m = damage.value;
  if (const auto& patch = c.evidence[EvidenceKind::kPatchWidth]) {
    base.measured.patch_width_m = patch->value;
  }
  c.scenario = base;

  // The spring model cannot leave a crush depth: that item weighs the crush model's answer.
  core::EvidenceParams spring_evidence = c.evidence;
  spring_evidence[EvidenceKind::kCrushDepth].reset();
  PosteriorOptions po;
  po.samples = options.samples;
  po.seed = options.seed;
  po.threads = options.threads;
  po.progress = options.progress;
  po.solve = CaseSolve(base, models::ModelKind::kSpring);
  // Quadrature on a speed scan: the damage need not rise with speed (a slower striker); an exact
  // damage length has no width to integrate over and keeps the root solve.
  po.method = damage.form == EvidenceSpread::kExact ? PosteriorMethod::kRootSolve
                                                    : PosteriorMethod::kSpeedScan;
  po.half_resolution_check = po.method == PosteriorMethod::kSpeedScan;
  po.min_effective_samples = 1.0;  // a small ESS is said in the answer, not refused
  po.evidence = spring_evidence;
  if (!po.evidence->approach_speed_prior_mps) {
    po.evidence->approach_speed_prior_mps = CaseSpeedPrior_mps(base);
    po.evidence->prior_written = "the struck car's speed + 0.5 to + 60 km/h (the case default)";
  }
  const std::array<double, 2> prior_mps = *po.evidence->approach_speed_prior_mps;
  c.prior_excludes = PriorExclusion(prior_mps, base.impact.target_speed_mps,
                                    !scenario.evidence.approach_speed_prior_mps.has_value());

  Attempt chosen;
  const core::BrakingQuestion& question = scenario.braking_question;
  if (question.Open()) {
    std::vector<core::Scenario> scenes;
    std::vector<Attempt> attempts;
    for (const core::BrakingHypothesis& h : question.hypotheses) {
      core::Scenario sh = base;
      (question.vehicle == "bullet" ? sh.bullet_driver : sh.target_driver) = h.driver;
      models::RequireCanRun(sh, models::ModelKind::kSpring);
      step("reconstruction: " + h.label);
      attempts.push_back(Reconstruct(sh, po));
      scenes.push_back(sh);
    }
    double max_log = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < attempts.size(); ++i) {
      if (attempts[i].solved && attempts[i].result.log_evidence > max_log) {
        max_log = attempts[i].result.log_evidence;
        c.favoured = static_cast<int>(i);
      }
    }
    double total = 0.0;
    for (const Attempt& a : attempts) {
      if (a.solved) total += std::exp(a.result.log_evidence - max_log);
    }
    for (std::size_t i = 0; i < attempts.size(); ++i) {
      BrakingAnswer b;
      b.label = question.hypotheses[i].label;
      b.written = question.hypotheses[i].written;
      b.solved = attempts[i].solved;
      b.note = attempts[i].note;
      if (b.solved) {
        b.posterior = attempts[i].result;
        b.probability = std::exp(b.posterior.log_evidence - max_log) / total;
        b.log10_bayes_factor = (b.posterior.log_evidence - max_log) / std::log(10.0);
      } else {
        b.log10_bayes_factor = -std::numeric_limits<double>::infinity();
      }
      c.braking.push_back(std::move(b));
    }
    if (c.favoured >= 0) {
      const auto f = static_cast<std::size_t>(c.favoured);
      chosen = attempts[f];
      c.scenario = scenes[f];
      // The runner-up: the solved hypothesis with the largest evidence after the favoured one.
      int second = -1;
      for (std::size_t i = 0; i < c.braking.size(); ++i) {
        if (i == f || !c.braking[i].solved) continue;
        if (second < 0 || c.braking[i].log10_bayes_factor >
                              c.braking[static_cast<std::size_t>(second)].log10_bayes_factor) {
          second = static_cast<int>(i);
        }
      }
      const BrakingAnswer& fav = c.braking[f];
      if (second < 0) {
        c.braking_note = "only \"" + fav.label +
                         "\" reproduces the evidence: every other hypothesis has no sample that "
                         "does";
      } else {
        const BrakingAnswer& next = c.braking[static_cast<std::size_t>(second)];
        const double log10_k = -next.log10_bayes_factor;
        const double k = std::pow(10.0, log10_k);
        const double se = std::hypot(fav.posterior.log_evidence_se, next.posterior.log_evidence_se);
        c.braking_note =
            "the evidence favours \"" + fav.label + "\" over \"" + next.label +
            "\" by a Bayes factor of " +
            (k < 1e4 ? core::Format("%.3g", k) : core::Format("10^%.1f", log10_k)) + " (" +
            BayesFactorWords(k) + " on Kass and Raftery's scale; posterior probability " +
            core::Format("%.3f", fav.probability) + " with equal prior odds)" +
            (std::log(k) < 2.0 * se
                 ? core::Format("; the factor is within twice its Monte Carlo error (%.2f in "
                                "ln K): more samples would be needed to tell",
                                se)
                 : "");
      }
    } else {
      chosen = attempts.front();
    }
  } else {
    step("reconstruction");
    chosen = Reconstruct(base, po);
    const core::DriverInputs& d = base.target_driver;
    c.braking_note =
        d.Any() ? "not open: the case fixes the struck car's driver inputs (" + d.source + ")"
                : "not open: the case gives the struck car no driver inputs (rolling "
                  "free) and no [braking_question]";
  }

  if (!chosen.solved) {
    const std::string under =
        question.Open() ? " under any of the braking hypotheses" : std::string();
    c.evidence_unmatched = chosen.note == "no sample reproduces the evidence";
    c.no_solution = c.evidence_unmatched
                        ? NoSolutionText(base, prior_mps, damage.value, options.samples, under)
                        : "the reconstruction cannot answer: " + chosen.note;
    c.reconstruction.scene_id = scenario.id;
    c.reconstruction.options = po;
    c.reconstruction.options.progress = nullptr;
    c.reconstruction.evidence = *po.evidence;
    c.reconstruction.prior_mps = prior_mps;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    c.reconstruction.closing_speed_mps = c.reconstruction.bullet_speed_mps =
        c.reconstruction.target_speed_mps = c.reconstruction.target_delta_v_mps =
            c.reconstruction.peak_target_ax_mps2 = Percentiles{nan, nan, nan};
    c.reconstruction.effective_samples = 0.0;
  } else {
    c.reconstruction = std::move(chosen.result);
  }
  const PosteriorResult& r = c.reconstruction;
  if (c.no_solution.empty() && r.effective_samples < kCaseMinEffectiveSamples) {
    c.few_samples = core::Format(
        "the interval rests on an effective sample size of %.1f of %d samples (below %.0f): the "
        "evidence is narrow for the prior; raise --samples",
        r.effective_samples, static_cast<int>(r.samples.size()), kCaseMinEffectiveSamples);
  }

  // Each evidence item beside the posterior's interval for it.
  const bool have = c.no_solution.empty();
  for (std::size_t i = 0; i < core::kEvidenceKinds; ++i) {
    const auto kind = static_cast<EvidenceKind>(i);
    if (!c.evidence[kind]) continue;
    EvidenceCheck check = ItemCheck(kind, *c.evidence[kind]);
    const double scale = DisplayOf(kind).scale;
    if (kind == EvidenceKind::kDamageLength) {
      check.use = check.spread_kind == "exact" ? "matched exactly (root solve)"
                                               : "matched with its noise (root solve)";
      if (have) {
        check.model = PosteriorOf(r, scale, [](const PosteriorSample& s) { return s.damage_m; });
      }
      check.verdict = have ? "matched" : "not reproduced";
    } else if (kind == EvidenceKind::kPatchWidth) {
      check.use = "prior of the patch-width input";
      if (have) {
        check.model =
            PosteriorOf(r, scale, [](const PosteriorSample& s) { return s.run.patch_width_m; });
      }
    } else if (kind == EvidenceKind::kCrushDepth) {
      check.use = "crush model only (the spring model leaves no crush)";
    } else {
      check.use = "likelihood";
      if (have) {
        check.model = PosteriorOf(
            r, scale, [kind](const PosteriorSample& s) { return EvidenceValue(s, kind); });
      }
    }
    if (check.model && check.verdict.empty()) check.verdict = Verdict(check, *check.model);
    c.evidence_checks.push_back(check);
  }
  // [measured] values without an uncertainty: checked against the posterior, not weighed.
  const core::MeasuredValues& m = scenario.measured;
  auto measured_check = [&](EvidenceKind kind, double value_si) {
    if (c.evidence[kind]) return;
    core::EvidenceItem item;
    item.value = value_si;
    EvidenceCheck check = ItemCheck(kind, item);
    check.spread_kind = "none given";
    if (kind == EvidenceKind::kCrushDepth) {
      check.use = "crush model only (the spring model leaves no crush)";
    } else {
      check.use = "checked ([measured], no uncertainty: not weighed)";
      if (have) {
        check.model = PosteriorOf(r, DisplayOf(kind).scale, [kind](const PosteriorSample& s) {
          return EvidenceValue(s, kind);
        });
        check.verdict = Verdict(check, *check.model);
      }
    }
    c.evidence_checks.push_back(check);
  };
  if (m.delta_v_mps) measured_check(EvidenceKind::kTargetDeltaV, std::abs(*m.delta_v_mps));
  if (m.peak_ax_g) measured_check(EvidenceKind::kTargetPeakAx, std::abs(*m.peak_ax_g) * kG_mps2);
  if (m.crush_depth_m) measured_check(EvidenceKind::kCrushDepth, *m.crush_depth_m);

  c.median_sample = have ? MedianSample(r) : -1;
  if (c.median_sample < 0) {
    c.sensitivity_note = "no median case: " + c.no_solution;
    for (EvidenceCheck& check : c.evidence_checks) {
      if (check.verdict.empty()) check.verdict = "no median case";
    }
    return c;
  }
  const core::Scenario median =
      SampleScenario(c.scenario, r, r.samples[static_cast<std::size_t>(c.median_sample)]);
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
  for (EvidenceCheck& check : c.evidence_checks) {
    if (check.name != DisplayOf(EvidenceKind::kCrushDepth).name) continue;
    check.verdict =
        options.other_models ? CrushVerdict(check, c.models[1]) : "the crush model was not run";
  }
  return c;
}

}  // namespace sideswipe::studies
