// Discovery of a missing force (docs/diagnosis.md "Discovery"): when the library leaves a time
// series unexplained, find the form of what is missing and add it as generic terms
// (core/generic_terms.h) that any run applies.
//  1. Screening. Every candidate term (each feature of core::TermFeatures() at each place it may
//     act: the bullet's and the target's x, y and yaw, the contact's normal and tangential) is
//     switched on with a small coefficient in a full simulation of the current model; the change
//     of the channels per unit coefficient is that term's column of the Jacobian of the
//     noise-weighted residual. So the missing generalised force is read off the residual through
//     the model itself (tire grip, the stick solve, the filter and the state's drift included),
//     not through an inverse of the equations of motion.
//  2. Sparse regression, forward stepwise: the kVerifiedCandidates terms whose column alone (with
//     k) lowers the linearised chi2 most are each fitted with k on full simulations (NLopt, from
//     the linear estimate); the best is added if it pays its BIC price (kSeriesBicThreshold +
//     ln n_eff); then all discovered coefficients are refitted together with k, the screening is
//     repeated from the new model, and so on, at most kMaxDiscoveredTerms terms.
//  4. Evidence, against the library's final model: dBIC < -kSeriesBicThreshold, the held-out
//     score (even/odd 0.1 s blocks) improves, the gap shrinks by kMinGapReduction, and the terms
//     carry over: on every second case given (the same hidden effect, another test or speed),
//     the terms with their coefficients fixed and only k refitted must predict better than the
//     library alone by more than noise could give, a likelihood-ratio test on that case's own
//     residual (carry_over.h); a term without which the second case is not significantly worse
//     is dropped (a term that acts as a time basis of the first case fails that). With no second
//     case the carry-over is reported as not checked.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analytic/generic_force_terms.h"
#include "core/generic_terms.h"
#include "core/scenario.h"
#include "diagnose/effect_fit.h"
#include "diagnose/gap.h"

namespace sideswipe::diagnose {

inline constexpr int kMaxDiscoveredTerms = 3;  ///< Terms added at most.
inline constexpr int kVerifiedCandidates = 4;  ///< Best screened candidates fitted in full.
/// Besides those, the best kPerPlaceCandidates of each other place (kExtraPlaceCandidates in all)
/// are fitted in full when their chi2 drop is at least kPlaceDropShare of the best one's.
inline constexpr int kPerPlaceCandidates = 2;
inline constexpr int kExtraPlaceCandidates = 4;
/// Best linear candidates run in full at their linear estimate to rank them.
inline constexpr int kNonlinearScreen = 24;
inline constexpr double kPlaceDropShare = 0.5;
inline constexpr int kScreenStride = 4;            ///< Every n-th sample of the screening residual.
inline constexpr double kScreenForceShare = 0.03;  ///< Screening step: share of peak normal force.
inline constexpr double kScreenFrictionShare = 0.03;  ///< Screening step of the friction scale.
inline constexpr int kVerifiedLawCandidates = 2;      ///< Best tire-law candidates fitted in full.
inline constexpr double kLawProbeFactor = 3.0;        ///< Tire-law probes at rep/3, rep, 3*rep.
inline constexpr double kFrictionProbeShare = 0.3;    ///< Friction-law probes: +-30 % at the peak.
inline constexpr double kLawSpan = 4.0;  ///< A tire law's first coefficient: within this factor.
/// A tire law's representative slip and cornering stiffness per unit load (passenger-car order:
/// 10-20 per rad) and the largest one fitted (stiffer tires make stiff runs) [m/s, 1/rad].
inline constexpr double kRepresentativeSlip_mps = 0.1;
inline constexpr double kRepresentativeCornering_per_rad = 12.0;
inline constexpr double kMaxCornering_per_rad = 40.0;
inline constexpr double kVerifySpan = 5.0;  ///< A screened coefficient's fit: within 5|c|.
inline constexpr double kRefitSpan = 1.5;   ///< The joint refit: within 1.5|c| of each.

/// A case as discovery sees it: its data and how a model scores on it.
struct DiscoveryCase {
  const SeriesData* data = nullptr;
  std::function<ChannelGrid(const core::Scenario&)> grid;  ///< Model channels on its grid.
  core::Scenario scene;  ///< The case's scene with the library effects the first case named.
};

struct DiscoveredTerm {
  std::string name;  ///< Feature name, e.g. "sgn_u".
  std::string unit;  ///< Coefficient unit.
  double coefficient = 0.0;
  double std_error = 0.0;
  core::GenericTerm term;
};

/// What a discovered term at `place` is: "law" at a law place (a vehicle's tire lateral law, the
/// contact's friction law), "force" elsewhere (a force or moment added to the equations of
/// motion). Issue 29's contract; "measurement" is for the places of the instruments.
std::string TermKind(core::TermPlace place);

/// One place where discovered terms act (diagnosis.json "discovered").
struct Discovered {
  std::string kind;       ///< TermKind of the place.
  std::string acts_on;    ///< "bullet", "target" or "contact".
  std::string direction;  ///< "x", "y", "yaw", "normal" or "tangential".
  std::vector<DiscoveredTerm> terms;
  double gap_before = 0.0, gap_after = 0.0;
  double peak_force = 0.0;  ///< Largest |sum of the terms| along the final run [N or N m].
  std::string interpretation;
};

/// A screened candidate (for the report).
struct ScreenedTerm {
  std::string place;  ///< e.g. "target x".
  std::string feature;
  double delta_chi2 = 0.0;  ///< Linearised chi2 drop on its own [-].
};

struct DiscoveryResult {
  bool tried = false;
  bool accepted = false;
  std::string reason;                  ///< Why accepted or not.
  std::vector<Discovered> discovered;  ///< Empty unless accepted.
  core::Scenario model;                ///< The current model with the accepted terms.
  double chi2 = 0.0, gap = 0.0;
  int free_parameters = 0;
  double delta_bic = 0.0;
  double heldout = 0.0, heldout_current = 0.0;
  std::string carry_over;              ///< "passed on N case(s)", "failed ...", "not checked ...".
  std::vector<std::string> dropped;    ///< Terms rejected by the carry-over.
  std::vector<ScreenedTerm> screened;  ///< Best single candidates of the first round.
  int model_runs = 0;
};

struct DiscoveryOptions {
  int verify_evaluations = 36;  ///< Model runs to fit one screened candidate with k.
  int refit_evaluations = 120;  ///< Model runs of the joint refit.
  int heldout_evaluations = 40;
  int carry_over_evaluations = 40;  ///< Model runs to refit k on a second case (the check).
  int selection_evaluations = 16;   ///< The same while selecting (k near its calibration).
  double bic_threshold = 10.0;      ///< kSeriesBicThreshold.
  double min_gap_reduction = 0.05;
  bool parallel = true;
};

/// What discovered terms must beat: the library's final model on the first case.
struct DiscoveryReference {
  double chi2 = 0.0;
  int free_parameters = 1;
  double heldout = 0.0;
  double gap = 0.0;
};

/// Feature inputs at each recorded sample of `trajectory` (rates by central differences).
std::vector<analytic::TermInputs> InputsAlong(const core::Trajectory& trajectory);
/// The largest |feature| along `along` for a term at `place` (screening steps: kScreenForceShare).
double MaxAbsFeature(const std::vector<analytic::TermInputs>& along, int feature,
                     core::TermPlace place);

/// Discovers missing terms on `first` starting from `start` (with `start_parameters` free
/// parameters: the library's final model, or the calibrated base when the library's effects are
/// in doubt), judged against `reference`; `stiffness` is the k parameter refitted with the terms.
/// `second` (scenes without effects: the start's effects are copied in) may be empty.
DiscoveryResult Discover(const DiscoveryCase& first, const core::Scenario& start,
                         int start_parameters, const DiscoveryReference& reference,
                         const FitParam& stiffness, const std::vector<DiscoveryCase>& second,
                         const DiscoveryOptions& options = {});

/// Words a reconstruction engineer reads for the terms at one place.
std::string InterpretTerms(const Discovered& d, const core::Scenario& scene);

}  // namespace sideswipe::diagnose
