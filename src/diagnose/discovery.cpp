// Discovery of a missing force: see discovery.h.
#include "diagnose/discovery.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <limits>
#include <sstream>

#include "analytic/generic_force_terms.h"
#include "analytic/tire_slip_law.h"
#include "core/text_format.h"
#include "core/units.h"
#include "diagnose/carry_over.h"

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

std::string TermKind(core::TermPlace place) { return core::IsLawPlace(place) ? "law" : "force"; }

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
    // Roll features (zero unless the run has roll): the first sample's bodies are unrolled.
    in.roll.roll_rad = {s[i].bullet.roll_rad, s[i].target.roll_rad};
    if (dt > 0.0) {
      in.roll.roll_rate_radps = {(s[b].bullet.roll_rad - s[a].bullet.roll_rad) / dt,
                                 (s[b].target.roll_rad - s[a].target.roll_rad) / dt};
    }
    in.roll.height_change_m = s[i].contact.height_m - s.front().contact.height_m;
    out.push_back(in);
  }
  return out;
}

namespace {

int VehicleOf(TermPlace place) { return core::PlaceBody(place) == "bullet" ? 0 : 1; }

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

/// True when `model` has terms at `place`.
bool HasTerms(const core::Scenario& model, TermPlace place) {
  for (const GenericTerm& t : model.effects.terms) {
    if (t.place == place) return true;
  }
  return false;
}

int TireVehicle(TermPlace place) { return place == TermPlace::kBulletTires ? 0 : 1; }

/// The tire law of the vehicle of tire place `place` in `model`, with `terms`.
analytic::TireLaw TireLawOf(const core::Scenario& model, TermPlace place,
                            std::vector<GenericTerm> terms = {}) {
  return analytic::TireLaw::Of(TireVehicle(place) == 0 ? model.bullet : model.target,
                               model.tires.mu, std::move(terms));
}

/// The coefficient of a tire-law feature that gives, at a representative slip (kRepresentativeSlip
/// at the speed floor, the mean axle load), the force of a cornering stiffness of
/// kRepresentativeCornering_per_rad per unit load (a passenger-car tire's order of magnitude).
double RepresentativeTireCoefficient(const core::Scenario& model, TermPlace place, int feature) {
  const analytic::TireLaw law = TireLawOf(model, place);
  analytic::TermInputs in;
  in.axle_vy_mps = kRepresentativeSlip_mps;
  in.axle_speed_mps = analytic::kCorneringMinSpeed_mps;
  in.axle_load_N = 0.5 * (law.front_load_N + law.rear_load_N);
  const double f = analytic::FeatureValue(feature, in, 0);
  const double force = -kRepresentativeCornering_per_rad *
                       std::atan(kRepresentativeSlip_mps / in.axle_speed_mps) * in.axle_load_N;
  return f != 0.0 ? force / f : 0.0;
}

/// The grip limit of an axle of mean load on the vehicle of `place` [N].
double TireLoadScale(const core::Scenario& model, TermPlace place) {
  const analytic::TireLaw law = TireLawOf(model, place);
  return law.mu * 0.5 * (law.front_load_N + law.rear_load_N);
}

/// Largest |feature| of a tire-law feature over both axles along a run.
double TireFeatureScale(const core::Scenario& model, TermPlace place, int feature,
                        const std::vector<analytic::TermInputs>& along) {
  const analytic::TireLaw law = TireLawOf(model, place);
  double m = 0.0;
  for (const analytic::TermInputs& in : along) {
    for (int axle = 0; axle < 2; ++axle) {
      const analytic::TermInputs a = law.AxleInputs(axle, in.body[TireVehicle(place)]);
      m = std::max(m, std::abs(analytic::FeatureValue(feature, a, 0)));
    }
  }
  return m;
}

/// The fitted parameter of term `t`, at index `index` of a scene's terms: linear within
/// `span`*|c| of its value; the first term of a tire law (whose base, the grip constraint, is the
/// limit of an infinitely stiff tire) in log space with its sign kept, within a factor
/// kLawSpan and below kMaxCornering_per_rad's equivalent, so that a fit neither flips the law
/// into an unstable one nor wanders into stiff runs.
FitParam CoefficientParam(const core::Scenario& s, const GenericTerm& t, std::size_t index,
                          double span, const std::string& name) {
  const double c = t.coefficient;
  int at_place = 0;
  for (const GenericTerm& u : s.effects.terms) at_place += u.place == t.place ? 1 : 0;
  const bool tires = t.place == TermPlace::kBulletTires || t.place == TermPlace::kTargetTires;
  if (tires && at_place <= 1 && c != 0.0) {
    const double rep = std::abs(RepresentativeTireCoefficient(s, t.place, t.feature));
    const double cap = rep * kMaxCornering_per_rad / kRepresentativeCornering_per_rad;
    const double mag = std::min(std::abs(c), cap);
    const double sign = c < 0.0 ? -1.0 : 1.0;
    return {name,
            std::min(mag / kLawSpan, cap / kLawSpan),
            std::min(mag * kLawSpan, cap),
            true,
            mag,
            [index, sign](core::Scenario& x, double v) {
              x.effects.terms[index].coefficient = sign * v;
            }};
  }
  const double w = span * std::abs(c) + 1e-12;
  return {name,  c - w,
          c + w, false,
          c,     [index](core::Scenario& x, double v) {
            x.effects.terms[index].coefficient = v; }};
}

/// k (from the model's value, within a factor 1.6) and the coefficients of the terms from
/// `first_new` on.
std::vector<FitParam> CoefficientParams(const FitParam& stiffness, const core::Scenario& model,
                                        std::size_t first_new, double span) {
  std::vector<FitParam> params{stiffness};
  params[0].start = model.contact.law.stiffness_N_per_m;
  params[0].lo = params[0].start / 1.6;
  params[0].hi = params[0].start * 1.6;
  for (std::size_t i = first_new; i < model.effects.terms.size(); ++i) {
    params.push_back(CoefficientParam(model, model.effects.terms[i], i, span,
                                      "c" + std::to_string(i - first_new)));
  }
  return params;
}

}  // namespace

std::string InterpretTerms(const Discovered& d, const core::Scenario& scene) {
  const bool contact = d.acts_on == "contact";
  if (d.direction == "tires" || d.direction == "friction") {
    // A law: the tire lateral law of a vehicle, or the friction coefficient's law.
    const bool tires = d.direction == "tires";
    std::ostringstream law;
    law << (tires ? "a lateral tire law on the " + d.acts_on +
                        " in place of its tires' grip: each axle's force is"
                  : "a friction law between the vehicles: the sliding friction coefficient "
                    "times (1");
    for (std::size_t i = 0; i < d.terms.size(); ++i) {
      const DiscoveredTerm& t = d.terms[i];
      const core::TermFeature& f = core::TermFeatures()[static_cast<std::size_t>(t.term.feature)];
      const std::string name(f.name);
      if (tires) {
        law << (i == 0 ? " " : " plus ");
        if (name == "alpha*load" || name == "alpha") {
          law << (t.coefficient <= 0.0 ? "a cornering stiffness of " : "a negative stiffness of ")
              << Sig(std::abs(t.coefficient)) << (name == "alpha" ? " N" : "")
              << " per rad of slip angle" << (name == "alpha" ? "" : " times the axle load");
        } else {
          law << Sig(t.coefficient) << " " << t.unit << " times " << f.meaning;
        }
      } else {
        law << (t.coefficient < 0.0 ? " - " : " + ") << Sig(std::abs(t.coefficient)) << " "
            << t.unit << " times " << f.meaning;
      }
    }
    law << (tires
                ? ", capped at the grip limit (mu times the axle load)"
                : "), so it " + std::string(d.terms.front().coefficient < 0.0 ? "falls" : "grows") +
                      " with " +
                      std::string(core::TermFeatures()[static_cast<std::size_t>(
                                                           d.terms.front().term.feature)]
                                      .meaning));
    law << "; about " << Sig(d.peak_force) << (tires ? " N" : "") << " at its largest";
    return law.str();
  }
  std::string where;
  if (contact) {
    where = d.direction == "normal"
                ? "an extra normal force between the vehicles"
                : "an extra tangential (friction-like) force between the vehicles";
  } else {
    const std::string body = "the " + d.acts_on;
    where = d.direction == "x"      ? "a longitudinal force on " + body
            : d.direction == "y"    ? "a lateral force on " + body
            : d.direction == "roll" ? "a roll moment on " + body + "'s body"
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
          << (t.coefficient < 0.0 ? "opposes" : "follows") << " "
          << f.meaning.substr(12, f.meaning.find(" (friction-like)") - 12)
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
  out << "; about " << Sig(d.peak_force) << " "
      << (d.direction == "yaw" || d.direction == "roll" ? "N m" : "N") << " at its largest";
  return out.str();
}

namespace {

/// `c` as the carry-over scores it: the starting model's effects, k from the case's own scene
/// within `k_span` either side.
CarryOverCase CarryOverCaseOf(const DiscoveryCase& c, const core::Scenario& start,
                              const FitParam& stiffness, double k_span) {
  CarryOverCase out{c.data, c.grid, c.scene, stiffness};
  out.scene.effects = start.effects;
  out.k.start = c.scene.contact.law.stiffness_N_per_m;
  out.k.lo = out.k.start / k_span;
  out.k.hi = out.k.start * k_span;
  return out;
}

/// A second case during the selection: its score with the terms chosen so far.
struct SecondCase {
  CarryOverCase c;
  CarryOverScore now;  ///< With the terms chosen so far.
};

/// The second cases at the start of the selection, k calibrated once on each (then refitted
/// near that calibration, within kRefitSpanK).
std::vector<SecondCase> StartSecondCases(const std::vector<DiscoveryCase>& second,
                                         const core::Scenario& start, const FitParam& stiffness,
                                         const DiscoveryOptions& options, std::atomic<int>& runs) {
  constexpr double kCalibrationSpanK = 3.0, kRefitSpanK = 1.6;
  std::vector<SecondCase> out;
  for (const DiscoveryCase& c2 : second) {
    SecondCase sc;
    sc.c = CarryOverCaseOf(c2, start, stiffness, kCalibrationSpanK);
    sc.now = ScoreCarryOverCase(sc.c, {}, options.carry_over_evaluations);
    runs += sc.now.evaluations;
    sc.c.k.start = sc.now.k_N_per_m;
    sc.c.k.lo = sc.c.k.start / kRefitSpanK;
    sc.c.k.hi = sc.c.k.start * kRefitSpanK;
    out.push_back(std::move(sc));
  }
  return out;
}

/// The covariance of k and the `kept` coefficients of `model` (its terms from `first_new` on)
/// from the Jacobian of the weighted residual at `final_grid` (probe runs as in
/// the screening), times `scale` (chi2 per degree of freedom, at least 1).
Eigen::MatrixXd TermCovariance(const DiscoveryCase& first, const core::Scenario& model,
                               const ChannelGrid& final_grid, std::size_t first_new,
                               const std::vector<GenericTerm>& kept, const FitParam& stiffness,
                               double scale, std::atomic<int>& runs) {
  const std::size_t count = kept.size();
  const SeriesData& data = *first.data;
  const Eigen::VectorXd base_w = WeightedResidual(data, final_grid, false);
  Eigen::MatrixXd jac(base_w.size(), static_cast<Eigen::Index>(count + 1));
  {
    const double k_now = model.contact.law.stiffness_N_per_m, dk = 0.01 * k_now;
    core::Scenario s = model;
    stiffness.set(s, k_now + dk);
    jac.col(0) = (WeightedResidual(data, first.grid(s), false) - base_w) / dk;
    ++runs;
  }
  for (std::size_t i = 0; i < count; ++i) {
    core::Scenario s = model;
    const double h = 0.02 * std::abs(kept[i].coefficient) + 1e-9;
    s.effects.terms[first_new + i].coefficient += h;
    jac.col(static_cast<Eigen::Index>(i + 1)) =
        (WeightedResidual(data, first.grid(s), false) - base_w) / h;
    ++runs;
  }
  return (jac.transpose() * jac).completeOrthogonalDecomposition().pseudoInverse() * scale;
}

/// The `kept` terms of `model` grouped by place in the order chosen, each with its standard
/// error from `cov`, its largest force along `along`, and the gap before and after it
/// cumulatively (from `gap_current` to `gap_new`).
std::vector<Discovered> GroupByPlace(const DiscoveryCase& first, const core::Scenario& model,
                                     std::size_t first_new, const std::vector<GenericTerm>& kept,
                                     const Eigen::MatrixXd& cov,
                                     const std::vector<analytic::TermInputs>& along,
                                     double gap_current, double gap_new) {
  const std::vector<core::TermFeature>& features = core::TermFeatures();
  std::vector<TermPlace> order;
  for (const GenericTerm& t : kept) {
    if (std::find(order.begin(), order.end(), t.place) == order.end()) order.push_back(t.place);
  }
  std::vector<Discovered> out;
  std::vector<GenericTerm> so_far;
  double gap_prev = gap_current;
  for (TermPlace p : order) {
    Discovered d;
    d.kind = TermKind(p);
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
    const bool tires = p == TermPlace::kBulletTires || p == TermPlace::kTargetTires;
    std::vector<GenericTerm> at_place;
    for (const DiscoveredTerm& t : d.terms) at_place.push_back(t.term);
    const analytic::TireLaw law = tires ? TireLawOf(model, p, at_place) : analytic::TireLaw{};
    for (const analytic::TermInputs& in : along) {
      double sum = 0.0;
      if (tires) {
        for (int axle = 0; axle < 2; ++axle) {
          sum = std::max(sum, std::abs(law.AxleForce_N(axle, in.body[TireVehicle(p)])));
        }
      } else {
        for (const DiscoveredTerm& t : d.terms) {
          sum += t.coefficient * analytic::FeatureValue(t.term.feature, in, VehicleOf(p));
        }
      }
      d.peak_force = std::max(d.peak_force, std::abs(sum));
    }
    d.gap_before = gap_prev;
    if (so_far.size() == kept.size()) {
      d.gap_after = gap_new;
    } else {
      core::Scenario partial = model;
      partial.effects.terms.resize(first_new);
      for (const GenericTerm& t : so_far) partial.effects.terms.push_back(t);
      d.gap_after = MeanGap(ChannelGaps(*first.data, first.grid(partial)));
    }
    gap_prev = d.gap_after;
    d.interpretation = InterpretTerms(d, model);
    out.push_back(d);
  }
  return out;
}

}  // namespace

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
  std::atomic<int> runs{0};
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
  auto with_terms = [first_new](const core::Scenario& base, const std::vector<GenericTerm>& terms) {
    core::Scenario s = base;
    s.effects.terms.resize(first_new);
    for (const GenericTerm& t : terms) s.effects.terms.push_back(t);
    return s;
  };

  // The second cases: the starting model's effects, k calibrated once; a candidate is scored
  // there with its coefficients fixed and only k refitted (the carry-over, used in the selection).
  std::vector<SecondCase> seconds = StartSecondCases(second, current, stiffness, options, runs);
  std::string selection_note;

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
    auto taken = [&](TermPlace place, int f) {
      for (const GenericTerm& t : chosen_terms) {
        if (t.place == place && t.feature == f) return true;
      }
      return false;
    };

    // Linear screening: every place whose base is at coefficient 0 (a tire law only once the
    // vehicle has one; before that its base, the grip constraint, is a limit: law candidates).
    std::vector<Column> cols;
    std::vector<std::vector<GenericTerm>> law_probes;  // per law candidate, its probe values
    for (int p = 0; p < core::kTermPlaceCount; ++p) {
      const auto place = static_cast<TermPlace>(p);
      const bool tires = place == TermPlace::kBulletTires || place == TermPlace::kTargetTires;
      const bool has_law = HasTerms(model, place);
      // A roll moment needs a body that rolls (the model refuses it otherwise).
      if (core::IsRollPlace(place) && !model.effects.BodyRollOn()) continue;
      for (std::size_t f = 0; f < features.size(); ++f) {
        const int fi = static_cast<int>(f);
        if (!core::FeatureAllowed(place, fi) || taken(place, fi)) continue;
        if (tires && !has_law) {
          const double rep = RepresentativeTireCoefficient(model, place, fi);
          law_probes.push_back({{place, fi, rep / kLawProbeFactor},
                                {place, fi, rep},
                                {place, fi, rep * kLawProbeFactor}});
          continue;
        }
        const double scale =
            tires ? TireFeatureScale(model, place, fi, along) : MaxAbsFeature(along, fi, place);
        if (!(scale > 1e-9)) continue;
        if (place == TermPlace::kContactFriction && !has_law) {
          // A friction law also changes when the contact sticks or slides, which a small step
          // does not show: probed as a law too, at +-kFrictionProbeShare of the coefficient.
          law_probes.push_back({{place, fi, kFrictionProbeShare / scale},
                                {place, fi, -kFrictionProbeShare / scale}});
        }
        const double force = place == TermPlace::kContactFriction ? kScreenFrictionShare
                             : tires ? kScreenForceShare * TireLoadScale(model, place)
                                     : kScreenForceShare * peak_normal_N;
        cols.push_back({place, fi, force / scale, {}});
      }
    }
    // Probe runs: one per column plus k, spread over two threads.
    auto probe = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        core::Scenario s = model;
        s.effects.terms.push_back({cols[i].place, cols[i].feature, cols[i].step});
        try {
          cols[i].j = (WeightedResidual(data, first.grid(s), false) - base_w) / cols[i].step;
        } catch (const std::exception&) {
          cols[i].j = Eigen::VectorXd::Zero(base_w.size());
        }
        ++runs;
      }
    };
    if (options.parallel) {
      const std::size_t half = cols.size() / 2;
      auto f1 = std::async(std::launch::async, probe, 0, half);
      probe(half, cols.size());
      f1.get();
    } else {
      probe(0, cols.size());
    }
    Eigen::VectorXd k_col;
    {
      core::Scenario s = model;
      stiffness.set(s, k_now + dk);
      k_col = (WeightedResidual(data, grid(s), false) - base_w) / dk;
      ++runs;
    }
    std::vector<int> idx;
    double chi2_now = SolveLs(r, k_col, cols, idx, nullptr);
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (cols[i].j.squaredNorm() <= 0.0) continue;
      ranked.push_back(
          {SolveLs(r, k_col, cols, {static_cast<int>(i)}, nullptr), static_cast<int>(i)});
    }
    std::sort(ranked.begin(), ranked.end());
    if (round == 0) {
      for (std::size_t i = 0; i < ranked.size() && i < 12; ++i) {
        const Column& c = cols[static_cast<std::size_t>(ranked[i].second)];
        out.screened.push_back({PlaceName(c.place), std::string(features[c.feature].name),
                                chi2_now - ranked[i].first});
      }
    }
    // A one-step nonlinear screen: the kNonlinearScreen best by the linear drop are each run in
    // full at their linear estimate (k at its own), and ranked by that run's chi2. A large
    // missing force (a brake of a tenth of a vehicle's weight) changes when the contact sticks
    // and how far the vehicles travel, so the linear drop misranks it; one run at the estimate
    // sees what the force really does.
    {
      const std::size_t n_nl = std::min(ranked.size(), static_cast<std::size_t>(kNonlinearScreen));
      std::vector<double> actual(n_nl, kFailedObjective);
      auto nl_probe = [&](std::size_t parity) {
        for (std::size_t i = parity; i < n_nl; i += 2) {
          Eigen::VectorXd coef;
          SolveLs(r, k_col, cols, {ranked[i].second}, &coef);
          const Column& c = cols[static_cast<std::size_t>(ranked[i].second)];
          core::Scenario s = model;
          stiffness.set(s, std::clamp(k_now + coef[0], k_now / 1.6, k_now * 1.6));
          s.effects.terms.push_back({c.place, c.feature, coef[1]});
          try {
            actual[i] = chi2_of(s);
          } catch (const std::exception&) {
          }
          ++runs;
        }
      };
      if (options.parallel && n_nl > 1) {
        auto f1 = std::async(std::launch::async, nl_probe, 1);
        nl_probe(0);
        f1.get();
      } else {
        nl_probe(0);
        nl_probe(1);
      }
      // The linear drop of a column scales its run's chi2 into the linear ranking's terms.
      for (std::size_t i = 0; i < n_nl; ++i) ranked[i].first = actual[i] - chi2_model + chi2_now;
      std::sort(ranked.begin(), ranked.begin() + static_cast<long>(n_nl));
      ranked.resize(n_nl);
    }
    // The best kVerifiedCandidates overall, and the best of each other place whose linear drop
    // is at least kPlaceDropShare of the best: the columns of one place are strongly correlated
    // (a force on the target that grows with the overlap, its travel or the normal force), and a
    // far-from-linear case (a large missing force) must not let them crowd out the place where
    // the force really acts, which only a full fit can tell.
    {
      std::vector<std::pair<double, int>> kept;
      std::vector<int> per_place(core::kTermPlaceCount, 0);  // candidates kept per place
      const double best_drop = ranked.empty() ? 0.0 : chi2_now - ranked.front().first;
      int extra = 0;
      for (std::size_t i = 0; i < ranked.size(); ++i) {
        const auto place =
            static_cast<std::size_t>(cols[static_cast<std::size_t>(ranked[i].second)].place);
        if (i < static_cast<std::size_t>(kVerifiedCandidates)) {
          kept.push_back(ranked[i]);
          per_place[place] = kVerifiedCandidates;  // a place of the best ones needs no more
        } else if (per_place[place] < kPerPlaceCandidates && extra < kExtraPlaceCandidates &&
                   chi2_now - ranked[i].first >= kPlaceDropShare * best_drop) {
          kept.push_back(ranked[i]);
          ++per_place[place];
          ++extra;
        }
      }
      ranked = kept;
    }
    // The law candidates are screened by full runs at a few values (a tire law about a
    // representative one); the best kVerifiedLawCandidates of them are verified.
    std::vector<std::pair<double, GenericTerm>> laws;
    {
      std::vector<std::pair<std::size_t, GenericTerm>> probes;
      for (std::size_t g = 0; g < law_probes.size(); ++g) {
        for (const GenericTerm& t : law_probes[g]) probes.push_back({g, t});
      }
      std::vector<double> scores(probes.size(), kFailedObjective);
      auto law_probe = [&](std::size_t parity) {
        for (std::size_t i = parity; i < probes.size(); i += 2) {
          core::Scenario s = model;
          s.effects.terms.push_back(probes[i].second);
          try {
            scores[i] = chi2_of(s);
          } catch (const std::exception&) {
          }
          ++runs;
        }
      };
      if (options.parallel && probes.size() > 1) {
        auto f1 = std::async(std::launch::async, law_probe, 1);
        law_probe(0);
        f1.get();
      } else {
        law_probe(0);
        law_probe(1);
      }
      std::vector<std::pair<double, GenericTerm>> best_of(law_probes.size(),
                                                          {kFailedObjective, GenericTerm{}});
      for (std::size_t i = 0; i < probes.size(); ++i) {
        auto& b = best_of[probes[i].first];
        if (scores[i] < b.first) b = {scores[i], probes[i].second};
      }
      for (const auto& b : best_of) {
        if (b.first < chi2_model) laws.push_back(b);
      }
      std::sort(laws.begin(), laws.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      if (laws.size() > static_cast<std::size_t>(kVerifiedLawCandidates))
        laws.resize(kVerifiedLawCandidates);
    }
    // Verify the candidates on full simulations, each fitted with k (the terms chosen before
    // held).
    std::vector<GenericTerm> candidates;
    for (const auto& [c2, i] : ranked) {
      Eigen::VectorXd coef;
      SolveLs(r, k_col, cols, {i}, &coef);
      candidates.push_back({cols[static_cast<std::size_t>(i)].place,
                            cols[static_cast<std::size_t>(i)].feature, coef[1]});
    }
    for (const auto& law : laws) candidates.push_back(law.second);
    auto verify = [&](const GenericTerm& t) {
      core::Scenario s = model;
      s.effects.terms.push_back(t);
      std::vector<FitParam> params{stiffness};
      params[0].start = k_now;
      params[0].lo = k_now / 1.6;
      params[0].hi = k_now * 1.6;
      params.push_back(CoefficientParam(s, t, s.effects.terms.size() - 1, kVerifySpan, "c"));
      return FitParameters(s, params, chi2_of, options.verify_evaluations,
                           {{0.5, 0.4}, {0.5, 0.6}, {0.5, 0.45}}, 1);
    };
    std::vector<FitOutcome> verified(candidates.size());
    std::vector<double> carried(candidates.size(), 0.0);  // relative chi2 drop on the seconds
    std::vector<bool> carries(candidates.size(), seconds.empty());
    const double price = options.bic_threshold + ln_n;
    auto check = [&](std::size_t i) {
      verified[i] = verify(candidates[i]);
      runs += verified[i].evaluations;
      if (chi2_model - verified[i].objective < price || seconds.empty()) return;
      std::vector<GenericTerm> terms = chosen_terms;
      terms.push_back(verified[i].scenario.effects.terms.back());
      bool all = true;
      double gain = 0.0;
      for (const SecondCase& sc : seconds) {
        const CarryOverScore s2 = ScoreCarryOverCase(sc.c, terms, options.selection_evaluations);
        runs += s2.evaluations;
        all = all && JudgeCarryOver(sc.now, s2, 1).passed;
        gain += (sc.now.chi2 - s2.chi2) / std::max(sc.now.chi2, 1e-300);
      }
      carries[i] = all;
      carried[i] = gain / static_cast<double>(seconds.size());
    };
    if (options.parallel && candidates.size() > 1) {
      auto worker = [&](std::size_t parity) {
        for (std::size_t i = parity; i < candidates.size(); i += 2) check(i);
      };
      auto f1 = std::async(std::launch::async, worker, 1);
      worker(0);
      f1.get();
    } else {
      for (std::size_t i = 0; i < candidates.size(); ++i) check(i);
    }
    // Take the candidate that pays its price on the first case and carries over to the seconds
    // with its coefficients fixed; among those, the largest relative chi2 drop over both (a law
    // predicts the second case, a time basis of the first does not).
    int best = -1;
    double best_score = 0.0;
    int first_only = 0;
    for (std::size_t i = 0; i < verified.size(); ++i) {
      const double drop = chi2_model - verified[i].objective;
      if (drop < price) continue;
      if (!carries[i]) {
        ++first_only;
        continue;
      }
      const double score = drop / std::max(chi2_model, 1e-300) + carried[i];
      if (best < 0 || score > best_score) {
        best = static_cast<int>(i);
        best_score = score;
      }
    }
    if (best < 0) {
      if (first_only > 0) {
        selection_note = "round " + std::to_string(round + 1) + ": " + std::to_string(first_only) +
                         " candidate(s) fit the first case but none predicts the second";
      }
      break;
    }
    model = verified[static_cast<std::size_t>(best)].scenario;
    chi2_model = verified[static_cast<std::size_t>(best)].objective;
    chosen_terms.push_back(model.effects.terms.back());
    if (chosen_terms.size() > 1) {
      // Refit all the discovered coefficients with k on full simulations.
      const FitOutcome fit =
          FitParameters(model, CoefficientParams(stiffness, model, first_new, kRefitSpan), chi2_of,
                        options.refit_evaluations);
      runs += fit.evaluations;
      if (fit.objective < chi2_model) {
        model = fit.scenario;
        chi2_model = fit.objective;
      }
      for (std::size_t i = 0; i < chosen_terms.size(); ++i) {
        chosen_terms[i] = model.effects.terms[first_new + i];
      }
    }
    for (SecondCase& sc : seconds) {
      sc.now = ScoreCarryOverCase(sc.c, chosen_terms, options.selection_evaluations);
      runs += sc.now.evaluations;
    }
  }
  if (chosen_terms.empty()) {
    out.reason =
        selection_note.empty()
            ? "no candidate term pays its BIC price"
            : "no candidate term pays its BIC price and carries over (" + selection_note + ")";
    out.model_runs = runs;
    return out;
  }

  // Carry-over on the second cases: k refitted, the terms fixed (carry_over.h).
  std::vector<CarryOverCase> carry_cases;
  for (const DiscoveryCase& c2 : second) {
    carry_cases.push_back(CarryOverCaseOf(c2, current, stiffness, 3.0));
  }
  const CarryOverOutcome carry =
      CheckCarryOver(carry_cases, chosen_terms, options.carry_over_evaluations);
  runs += carry.model_runs;
  std::vector<GenericTerm> kept = carry.kept;
  const int passed = carry.passed;
  for (const GenericTerm& t : carry.dropped) {
    out.dropped.push_back(PlaceName(t.place) + " " + std::string(features[t.feature].name));
  }
  if (second.empty()) {
    out.carry_over = "not checked: no second case with the same hidden effect was given";
  } else {
    out.carry_over =
        (passed == static_cast<int>(second.size()) ? "passed: " : "failed: ") + carry.summary;
  }
  if (kept.empty()) {
    out.reason = "every term was rejected by the carry-over (" + carry.summary + ")";
    out.model_runs = runs;
    return out;
  }
  if (kept.size() != chosen_terms.size()) {
    // Refit what is left on the first case.
    model = with_terms(model, kept);
    const std::vector<FitParam> params = CoefficientParams(stiffness, model, first_new, 3.0);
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
    const std::vector<FitParam> params = CoefficientParams(stiffness, model, first_new, 1.0);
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

  // Standard errors from the Jacobian at the final model; the terms grouped by place.
  core::Trajectory final_run;
  ModelChannelOptions final_options = data.grid;
  final_options.record_forces = true;
  const ChannelGrid final_grid = ModelChannels(model, final_options, final_run);
  ++runs;
  const double scale = std::max(1.0, chi2_new / std::max(n_eff - p_new, 1.0));
  const Eigen::MatrixXd cov =
      TermCovariance(first, model, final_grid, first_new, kept, stiffness, scale, runs);
  out.discovered = GroupByPlace(first, model, first_new, kept, cov, InputsAlong(final_run),
                                gap_current, gap_new);
  out.model = model;
  out.chi2 = chi2_new;
  out.gap = gap_new;
  out.free_parameters = p_new;
  out.model_runs = runs;
  return out;
}

}  // namespace sideswipe::diagnose
