// Discovery of a missing force: see discovery.h.
#include "diagnose/discovery.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <future>
#include <sstream>

#include "analytic/generic_force_terms.h"
#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::diagnose {
namespace {

using core::GenericTerm;
using core::TermPlace;

/// The noise-weighted residual (model - data) of `grid` on every kScreenStride-th sample, so that
/// its squared norm approximates Chi2.
Eigen::VectorXd WeightedResidual(const SeriesData& data, const ChannelGrid& grid,
                                 bool subtract_data) {
  std::size_t n = 0;
  for (const ChannelData& ch : data.channels)
    n += (ch.t_s.size() + kScreenStride - 1) / kScreenStride;
  Eigen::VectorXd out(static_cast<Eigen::Index>(n));
  Eigen::Index k = 0;
  for (const ChannelData& ch : data.channels) {
    const double w = std::sqrt(ch.weight * kScreenStride) / ch.sigma;
    for (std::size_t i = 0; i < ch.t_s.size(); i += kScreenStride) {
      const double m = grid.At(ch.channel, ch.t_s[i]);
      out[k++] = w * (m - (subtract_data ? ch.value[i] : 0.0));
    }
  }
  return out;
}

}  // namespace

std::vector<analytic::TermInputs> InputsAlong(const core::Trajectory& trajectory) {
  std::vector<analytic::TermInputs> out;
  const std::vector<core::Sample>& s = trajectory.samples;
  if (s.empty()) return out;
  auto body = [](const core::VehicleSample& v) {
    return analytic::PlanarBodyState{v.x_m, v.y_m, v.psi_rad, v.u_mps, v.v_mps, v.r_radps};
  };
  const double position0 = s.front().contact.position_m;
  for (std::size_t i = 0; i < s.size(); ++i) {
    analytic::TermInputs in;
    in.body = {body(s[i].bullet), body(s[i].target)};
    in.at_start = {body(s.front().bullet), body(s.front().target)};
    in.in_contact = s[i].contact.state != core::ContactState::kOpen;
    in.overlap_m = s[i].contact.overlap_m;
    in.normal_N = s[i].contact.normal_force_N;
    in.tangent_N = s[i].contact.tangent_force_N;
    in.travel_m = s[i].contact.position_m - position0;
    const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < s.size() ? i + 1 : i;
    const double dt = s[b].t_s - s[a].t_s;
    if (dt > 0.0) {
      in.overlap_rate_mps = (s[b].contact.overlap_m - s[a].contact.overlap_m) / dt;
      in.slip_mps = (s[b].contact.position_m - s[a].contact.position_m) / dt;
    }
    out.push_back(in);
  }
  return out;
}

namespace {

int VehicleOf(TermPlace place) { return static_cast<int>(place) < 3 ? 0 : 1; }

}  // namespace

double MaxAbsFeature(const std::vector<analytic::TermInputs>& along, int feature, TermPlace place) {
  double m = 0.0;
  for (const analytic::TermInputs& in : along) {
    m = std::max(m, std::abs(analytic::FeatureValue(feature, in, VehicleOf(place))));
  }
  return m;
}

namespace {

std::string PlaceName(TermPlace p) {
  return std::string(core::PlaceBody(p)) + " " + std::string(core::PlaceDirection(p));
}

/// `v` with `digits` decimals.
std::string Fixed(double v, int digits) { return core::Format("%.*f", digits, v); }

std::string Sig(double v, int digits = 3) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

/// One candidate column of the screening.
struct Column {
  TermPlace place;
  int feature;
  double step;        ///< Coefficient of the probe run.
  Eigen::VectorXd j;  ///< d(weighted residual) / d(coefficient).
};

struct Stepwise {
  std::vector<int> chosen;       ///< Indices into the columns.
  Eigen::VectorXd coefficients;  ///< Of k (first) and the chosen columns.
  double chi2 = 0.0;
};

/// Least squares of -r on the columns `idx` (with the nuisance column `k`): chi2 and coefficients.
double SolveLs(const Eigen::VectorXd& r, const Eigen::VectorXd& k, const std::vector<Column>& cols,
               const std::vector<int>& idx, Eigen::VectorXd* coef) {
  Eigen::MatrixXd a(r.size(), static_cast<Eigen::Index>(idx.size() + 1));
  a.col(0) = k;
  for (std::size_t i = 0; i < idx.size(); ++i)
    a.col(static_cast<Eigen::Index>(i + 1)) = cols[idx[i]].j;
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(-r);
  if (coef) *coef = c;
  return (r + a * c).squaredNorm();
}

}  // namespace

std::string InterpretTerms(const Discovered& d, const core::Scenario& scene) {
  const bool contact = d.acts_on == "contact";
  std::string where;
  if (contact) {
    where = d.direction == "normal"
                ? "an extra normal force between the vehicles"
                : "an extra tangential (friction-like) force between the vehicles";
  } else {
    const std::string body = "the " + d.acts_on;
    where = d.direction == "x"   ? "a longitudinal force on " + body
            : d.direction == "y" ? "a lateral force on " + body
                                 : "a yaw moment on " + body;
  }
  const double weight_N =
      (d.acts_on == "bullet" ? scene.bullet.mass_kg : scene.target.mass_kg) * core::units::kG_mps2;
  std::ostringstream out;
  out << where;
  for (std::size_t i = 0; i < d.terms.size(); ++i) {
    const DiscoveredTerm& t = d.terms[i];
    const core::TermFeature& f = core::TermFeatures()[static_cast<std::size_t>(t.term.feature)];
    const std::string name(f.name);
    out << (i == 0 ? " " : "; and ");
    if (name.rfind("sgn_", 0) == 0 && name != "fn*sgn_vs") {
      out << "of constant size " << Sig(std::abs(t.coefficient)) << " " << t.unit << " that "
          << (t.coefficient < 0.0 ? "opposes" : "follows") << " " << f.meaning.substr(12)
          << (t.coefficient < 0.0 ? " (friction-like, as a dragging brake or tire would give"
                                  : " (")
          << (d.direction == "x" && !contact
                  ? std::string(t.coefficient < 0.0 ? ", " : "") +
                        Sig(std::abs(t.coefficient) / weight_N, 2) + " times the vehicle's weight)"
                  : ")");
    } else if (name == "contact") {
      out << "of constant size " << Sig(t.coefficient) << " " << t.unit
          << " while the vehicles touch";
    } else if (name == "fn" || name == "ft") {
      out << "proportional to " << f.meaning << " (" << Sig(100.0 * t.coefficient) << " % of it"
          << (t.unit == "m" ? ", an arm of " + Sig(t.coefficient) + " m" : "") << ")";
    } else {
      out << "that " << (t.coefficient >= 0.0 ? "grows" : "falls") << " with " << f.meaning << " ("
          << Sig(t.coefficient) << " " << t.unit << ")";
    }
  }
  out << "; about " << Sig(d.peak_force) << " " << (d.direction == "yaw" ? "N m" : "N")
      << " at its largest";
  return out.str();
}

DiscoveryResult Discover(const DiscoveryCase& first, const core::Scenario& current,
                         int start_parameters, const DiscoveryReference& reference,
                         const FitParam& stiffness, const std::vector<DiscoveryCase>& second,
                         const DiscoveryOptions& options) {
  DiscoveryResult out;
  out.tried = true;
  out.model = current;
  out.chi2 = reference.chi2;
  out.free_parameters = reference.free_parameters;
  out.heldout_current = reference.heldout;
  const double current_heldout = reference.heldout;
  int runs = 0;
  const SeriesData& data = *first.data;
  auto grid = [&](const core::Scenario& s) { return first.grid(s); };
  const Objective chi2_of = [&](const core::Scenario& s) { return Chi2(data, grid(s)); };
  const double n_eff = EffectiveCount(data);
  const double ln_n = std::log(std::max(n_eff, 2.0));
  const double gap_current = reference.gap;
  out.gap = gap_current;

  core::Scenario model = current;
  const std::size_t first_new = model.effects.terms.size();
  std::vector<GenericTerm> chosen_terms;  // in the order chosen
  const std::vector<core::TermFeature>& features = core::TermFeatures();

  double chi2_model = chi2_of(current);
  ++runs;
  for (int round = 0; round < kMaxDiscoveredTerms; ++round) {
    // The current model's run: residual, feature scales, the k column.
    core::Trajectory scratch;
    ModelChannelOptions grid_options = data.grid;
    grid_options.record_forces = true;
    const ChannelGrid base_grid = ModelChannels(model, grid_options, scratch);
    ++runs;
    const Eigen::VectorXd r = WeightedResidual(data, base_grid, true);
    const Eigen::VectorXd base_w = WeightedResidual(data, base_grid, false);
    const std::vector<analytic::TermInputs> along = InputsAlong(scratch);
    double peak_normal_N = 0.0;
    for (const analytic::TermInputs& in : along)
      peak_normal_N = std::max(peak_normal_N, in.normal_N);
    if (!(peak_normal_N > 0.0)) break;
    const double k_now = model.contact.law.stiffness_N_per_m;
    const double dk = 0.02 * k_now;

    std::vector<Column> cols;
    for (int p = 0; p < core::kTermPlaceCount; ++p) {
      const auto place = static_cast<TermPlace>(p);
      for (std::size_t f = 0; f < features.size(); ++f) {
        if (features[f].own_vehicle && core::PlaceBody(place) == "contact") continue;
        bool taken = false;
        for (const GenericTerm& t : chosen_terms) {
          taken = taken || (t.place == place && t.feature == static_cast<int>(f));
        }
        if (taken) continue;
        const double scale = MaxAbsFeature(along, static_cast<int>(f), place);
        if (!(scale > 1e-9)) continue;
        const double force =
            kScreenForceShare * peak_normal_N * (core::PlaceUnit(place) == "N m" ? 1.0 : 1.0);
        cols.push_back({place, static_cast<int>(f), force / scale, {}});
      }
    }
    // Probe runs: one per column plus k, spread over two threads.
    auto probe = [&](std::size_t begin, std::size_t end) {
      int n = 0;
      for (std::size_t i = begin; i < end; ++i) {
        core::Scenario s = model;
        s.effects.terms.push_back({cols[i].place, cols[i].feature, cols[i].step});
        try {
          cols[i].j = (WeightedResidual(data, first.grid(s), false) - base_w) / cols[i].step;
        } catch (const std::exception&) {
          cols[i].j = Eigen::VectorXd::Zero(base_w.size());
        }
        ++n;
      }
      return n;
    };
    if (options.parallel) {
      const std::size_t half = cols.size() / 2;
      auto f1 = std::async(std::launch::async, probe, 0, half);
      runs += probe(half, cols.size());
      runs += f1.get();
    } else {
      runs += probe(0, cols.size());
    }
    Eigen::VectorXd k_col;
    {
      core::Scenario s = model;
      stiffness.set(s, k_now + dk);
      k_col = (WeightedResidual(data, grid(s), false) - base_w) / dk;
      ++runs;
    }
    // Forward stepwise selection.
    std::vector<int> idx;
    double chi2_now = SolveLs(r, k_col, cols, idx, nullptr);
    if (round == 0) {
      std::vector<ScreenedTerm> single;
      for (std::size_t i = 0; i < cols.size(); ++i) {
        if (cols[i].j.squaredNorm() <= 0.0) continue;
        const double c2 = SolveLs(r, k_col, cols, {static_cast<int>(i)}, nullptr);
        single.push_back(
            {PlaceName(cols[i].place), std::string(features[cols[i].feature].name), chi2_now - c2});
      }
      std::sort(single.begin(), single.end(), [](const ScreenedTerm& a, const ScreenedTerm& b) {
        return a.delta_chi2 > b.delta_chi2;
      });
      if (single.size() > 12) single.resize(12);
      out.screened = single;
    }
    // Verify the best linear candidates on full simulations, each fitted with k (the terms chosen
    // before held), and add the best if it pays its BIC price.
    const double price = options.bic_threshold + ln_n;
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (cols[i].j.squaredNorm() <= 0.0) continue;
      ranked.push_back(
          {SolveLs(r, k_col, cols, {static_cast<int>(i)}, nullptr), static_cast<int>(i)});
    }
    std::sort(ranked.begin(), ranked.end());
    if (ranked.size() > static_cast<std::size_t>(kVerifiedCandidates))
      ranked.resize(kVerifiedCandidates);
    auto verify = [&](int i) {
      Eigen::VectorXd coef;
      SolveLs(r, k_col, cols, {i}, &coef);
      core::Scenario s = model;
      s.effects.terms.push_back({cols[i].place, cols[i].feature, coef[1]});
      const double c = coef[1], span = 5.0 * std::abs(c) + 1e-12;
      std::vector<FitParam> params{stiffness};
      params[0].start = k_now;
      params[0].lo = k_now / 1.6;
      params[0].hi = k_now * 1.6;
      params.push_back({"c", c - span, c + span, false, c,
                        [index = s.effects.terms.size() - 1](core::Scenario& x, double v) {
                          x.effects.terms[index].coefficient = v;
                        }});
      return FitParameters(s, params, chi2_of, options.verify_evaluations,
                           {{0.5, 0.4}, {0.5, 0.6}, {0.5, 0.45}}, 1);
    };
    std::vector<FitOutcome> verified(ranked.size());
    if (options.parallel && ranked.size() > 1) {
      auto worker = [&](std::size_t parity) {
        for (std::size_t i = parity; i < ranked.size(); i += 2)
          verified[i] = verify(ranked[i].second);
      };
      auto f1 = std::async(std::launch::async, worker, 1);
      worker(0);
      f1.get();
    } else {
      for (std::size_t i = 0; i < ranked.size(); ++i) verified[i] = verify(ranked[i].second);
    }
    int best = -1;
    for (std::size_t i = 0; i < verified.size(); ++i) {
      runs += verified[i].evaluations;
      if (best < 0 || verified[i].objective < verified[static_cast<std::size_t>(best)].objective) {
        best = static_cast<int>(i);
      }
    }
    if (best < 0 || chi2_model - verified[static_cast<std::size_t>(best)].objective < price) break;
    model = verified[static_cast<std::size_t>(best)].scenario;
    chi2_model = verified[static_cast<std::size_t>(best)].objective;
    chosen_terms.push_back(model.effects.terms.back());
    if (chosen_terms.size() > 1) {
      // Refit all the discovered coefficients with k on full simulations.
      std::vector<FitParam> params{stiffness};
      params[0].start = model.contact.law.stiffness_N_per_m;
      params[0].lo = params[0].start / 1.6;
      params[0].hi = params[0].start * 1.6;
      for (std::size_t i = 0; i < chosen_terms.size(); ++i) {
        const double c = model.effects.terms[first_new + i].coefficient;
        const double span = 1.5 * std::abs(c) + 1e-12;
        params.push_back({"c" + std::to_string(i), c - span, c + span, false, c,
                          [index = first_new + i](core::Scenario& x, double v) {
                            x.effects.terms[index].coefficient = v;
                          }});
      }
      const FitOutcome fit = FitParameters(model, params, chi2_of, options.refit_evaluations);
      runs += fit.evaluations;
      if (fit.objective < chi2_model) {
        model = fit.scenario;
        chi2_model = fit.objective;
      }
      for (std::size_t i = 0; i < chosen_terms.size(); ++i) {
        chosen_terms[i] = model.effects.terms[first_new + i];
      }
    }
  }
  if (chosen_terms.empty()) {
    out.reason = "no candidate term pays its BIC price in the screening";
    out.model_runs = runs;
    return out;
  }

  auto with_terms = [&](const core::Scenario& base, const std::vector<GenericTerm>& terms) {
    core::Scenario s = base;
    s.effects.terms.resize(first_new);
    for (const GenericTerm& t : terms) s.effects.terms.push_back(t);
    return s;
  };
  // Carry-over on the second cases: k refitted, the terms fixed.
  std::vector<GenericTerm> kept = chosen_terms;
  int passed = 0;
  std::string carry;
  for (const DiscoveryCase& c2 : second) {
    const Objective chi2_2 = [&](const core::Scenario& s) { return Chi2(*c2.data, c2.grid(s)); };
    core::Scenario scene2 = c2.scene;  // with the library effects of the starting model
    scene2.effects = current.effects;
    FitParam k2 = stiffness;
    k2.start = c2.scene.contact.law.stiffness_N_per_m;
    k2.lo = k2.start / 3.0;
    k2.hi = k2.start * 3.0;
    auto score = [&](const std::vector<GenericTerm>& terms) {
      const FitOutcome f = FitParameters(with_terms(scene2, terms), {k2}, chi2_2, 40);
      runs += f.evaluations;
      return f.objective;
    };
    const double lib = score({});
    const double all = score(kept);
    const double n2 = std::log(std::max(EffectiveCount(*c2.data), 2.0));
    // Drop the terms whose removal predicts this case better.
    if (kept.size() > 1) {
      for (std::size_t i = kept.size(); i-- > 0;) {
        std::vector<GenericTerm> without = kept;
        without.erase(without.begin() + static_cast<long>(i));
        if (score(without) < all - n2) {
          out.dropped.push_back(PlaceName(kept[i].place) + " " +
                                std::string(features[kept[i].feature].name));
          kept = without;
        }
      }
    }
    const double best = kept.size() == chosen_terms.size() ? all : score(kept);
    const bool ok = !kept.empty() && lib - best > static_cast<double>(kept.size()) * n2;
    passed += ok ? 1 : 0;
    carry += (carry.empty() ? "" : "; ") + c2.scene.id + ": chi2 " + Fixed(lib, 0) +
             " (library) -> " + Fixed(best, 0) + " (with the terms fixed)" +
             (ok ? "" : ", not better by the terms' BIC price");
  }
  if (second.empty()) {
    out.carry_over = "not checked: no second case with the same hidden effect was given";
  } else {
    out.carry_over = (passed == static_cast<int>(second.size()) ? "passed: " : "failed: ") + carry;
  }
  if (kept.empty()) {
    out.reason = "every term was rejected by the carry-over (" + carry + ")";
    out.model_runs = runs;
    return out;
  }
  if (kept.size() != chosen_terms.size()) {
    // Refit what is left on the first case.
    model = with_terms(model, kept);
    std::vector<FitParam> params{stiffness};
    params[0].start = model.contact.law.stiffness_N_per_m;
    params[0].lo = params[0].start / 1.6;
    params[0].hi = params[0].start * 1.6;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const double c = kept[i].coefficient, span = 3.0 * std::abs(c) + 1e-12;
      params.push_back({"c" + std::to_string(i), c - span, c + span, false, c,
                        [index = first_new + i](core::Scenario& s, double v) {
                          s.effects.terms[index].coefficient = v;
                        }});
    }
    const FitOutcome fit = FitParameters(model, params, chi2_of, options.refit_evaluations);
    runs += fit.evaluations;
    model = fit.scenario;
    for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = model.effects.terms[first_new + i];
  }

  // Evidence on the first case.
  const double chi2_new = chi2_of(model);
  ++runs;
  const int p_new = start_parameters + static_cast<int>(kept.size());
  out.delta_bic =
      (chi2_new - reference.chi2) + static_cast<double>(p_new - reference.free_parameters) * ln_n;
  const double gap_new = MeanGap(ChannelGaps(data, grid(model)));
  ++runs;
  {
    std::vector<FitParam> params{stiffness};
    params[0].start = model.contact.law.stiffness_N_per_m;
    params[0].lo = params[0].start / 1.6;
    params[0].hi = params[0].start * 1.6;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const double c = kept[i].coefficient, span = 1.0 * std::abs(c) + 1e-12;
      params.push_back({"c" + std::to_string(i), c - span, c + span, false, c,
                        [index = first_new + i](core::Scenario& s, double v) {
                          s.effects.terms[index].coefficient = v;
                        }});
    }
    const Objective train = [&](const core::Scenario& s) {
      return Chi2(data, grid(s), Subset::kFitBlocks);
    };
    const FitOutcome refit = FitParameters(model, params, train, options.heldout_evaluations);
    runs += refit.evaluations;
    out.heldout = Chi2(data, grid(refit.scenario), Subset::kHeldOutBlocks);
    ++runs;
  }
  const bool bic_ok = out.delta_bic < -options.bic_threshold;
  const bool heldout_ok = out.heldout < current_heldout;
  const bool gap_ok = gap_current - gap_new >= options.min_gap_reduction * gap_current;
  const bool carry_ok = second.empty() || passed == static_cast<int>(second.size());
  out.accepted = bic_ok && heldout_ok && gap_ok && carry_ok;
  out.reason =
      out.accepted ? "justified (dBIC " + Fixed(out.delta_bic, 1) + ", held-out " +
                         Fixed(current_heldout, 0) + " -> " + Fixed(out.heldout, 0) + ")"
      : !bic_ok ? "dBIC " + Fixed(out.delta_bic, 1) + " above -" + Fixed(options.bic_threshold, 0)
      : !heldout_ok ? "held-out score does not improve"
      : !gap_ok     ? "gap shrinks by less than 5 %"
                    : "the terms do not carry over to the second case";
  if (!out.accepted) {
    out.model_runs = runs;
    return out;
  }

  // Standard errors from the Jacobian at the final model (probe runs as in the screening).
  core::Trajectory final_run;
  ModelChannelOptions final_options = data.grid;
  final_options.record_forces = true;
  const ChannelGrid final_grid = ModelChannels(model, final_options, final_run);
  ++runs;
  const Eigen::VectorXd base_w = WeightedResidual(data, final_grid, false);
  Eigen::MatrixXd jac(base_w.size(), static_cast<Eigen::Index>(kept.size() + 1));
  {
    const double k_now = model.contact.law.stiffness_N_per_m, dk = 0.01 * k_now;
    core::Scenario s = model;
    stiffness.set(s, k_now + dk);
    jac.col(0) = (WeightedResidual(data, grid(s), false) - base_w) / dk;
    ++runs;
  }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    core::Scenario s = model;
    const double h = 0.02 * std::abs(kept[i].coefficient) + 1e-9;
    s.effects.terms[first_new + i].coefficient += h;
    jac.col(static_cast<Eigen::Index>(i + 1)) =
        (WeightedResidual(data, grid(s), false) - base_w) / h;
    ++runs;
  }
  const double scale = std::max(1.0, chi2_new / std::max(n_eff - p_new, 1.0));
  const Eigen::MatrixXd cov =
      (jac.transpose() * jac).completeOrthogonalDecomposition().pseudoInverse() * scale;
  // Group the terms by place, in the order chosen; gap before/after cumulatively.
  const std::vector<analytic::TermInputs> along = InputsAlong(final_run);
  std::vector<TermPlace> order;
  for (const GenericTerm& t : kept) {
    if (std::find(order.begin(), order.end(), t.place) == order.end()) order.push_back(t.place);
  }
  std::vector<GenericTerm> so_far;
  double gap_prev = gap_current;
  for (TermPlace p : order) {
    Discovered d;
    d.acts_on = std::string(core::PlaceBody(p));
    d.direction = std::string(core::PlaceDirection(p));
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (kept[i].place != p) continue;
      DiscoveredTerm t;
      t.term = kept[i];
      t.name = std::string(features[kept[i].feature].name);
      t.unit = core::CoefficientUnit(p, kept[i].feature);
      t.coefficient = kept[i].coefficient;
      t.std_error = std::sqrt(
          std::max(cov(static_cast<Eigen::Index>(i + 1), static_cast<Eigen::Index>(i + 1)), 0.0));
      d.terms.push_back(t);
      so_far.push_back(kept[i]);
    }
    for (const analytic::TermInputs& in : along) {
      double sum = 0.0;
      for (const DiscoveredTerm& t : d.terms) {
        sum += t.coefficient * analytic::FeatureValue(t.term.feature, in, VehicleOf(p));
      }
      d.peak_force = std::max(d.peak_force, std::abs(sum));
    }
    d.gap_before = gap_prev;
    d.gap_after = so_far.size() == kept.size()
                      ? gap_new
                      : MeanGap(ChannelGaps(data, grid(with_terms(model, so_far))));
    gap_prev = d.gap_after;
    d.interpretation = InterpretTerms(d, model);
    out.discovered.push_back(d);
  }
  out.model = model;
  out.chi2 = chi2_new;
  out.gap = gap_new;
  out.free_parameters = p_new;
  out.model_runs = runs;
  return out;
}

}  // namespace sideswipe::diagnose
