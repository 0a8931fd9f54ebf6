// The immutable description of one sideswipe: two vehicles, the impact configuration, the contact
// and tire parameters, the measured values to compare with and the solver settings. Filled by
// scenario_loader from a scene TOML file; SI units inside.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/braking_question_section.h"
#include "core/driver_inputs.h"
#include "core/evidence_section.h"
#include "core/generic_terms.h"
#include "core/suspension_section.h"
#include "core/vehicle.h"

namespace sideswipe::core {

enum class StruckSide { kLeft, kRight };
enum class StrikingEnd { kFront, kRear };

/// The impact configuration at first contact (t = 0), docs/model.md "Start, end, integration".
struct ImpactConfig {
  StruckSide struck_side = StruckSide::kLeft;       ///< Side of the target that is struck.
  StrikingEnd bullet_corner = StrikingEnd::kFront;  ///< Bullet's front or rear corner strikes.
  double contact_point_x_m = 0.0;  ///< Target-frame x of the initial contact point [m].
  double approach_angle_rad =
      0.0;  ///< Angle of the bullet's travel to the target's +x [rad], (0, pi).
  double approach_speed_mps = 0.0;  ///< Bullet ground speed [m/s], > 0.
  double target_speed_mps = 0.0;    ///< Target forward speed at t = 0 [m/s] (0: at rest).

  /// Magnitude of the bullet's velocity relative to the target at first contact [m/s].
  double ClosingSpeed_mps() const;
};

/// Largest closing speed between the cars the low-speed sideswipe models stand behind [m/s]
/// (60 km/h; docs/input-bounds.md). Each car may move at road speed (an overtaking
/// sideswipe); what the contact sees is their relative speed.
inline constexpr double kMaxClosingSpeed_mps = 60.0 / 3.6;

/// Largest number of recorded samples, end_time_s * output_hz [-]: 200,000 samples are about
/// 70 MB of trajectory (docs/input-bounds.md).
inline constexpr double kMaxOutputSamples = 200000.0;
/// Most steps a 3-D run may take, end_time_s / scene3d.time_step_s (docs/input-bounds.md): its
/// work bounded as the planar run's samples are, with room for a run to rest at road speed (600 s,
/// the longest end time, at the default 0.5 ms step is 1.2e6 steps).
inline constexpr double kMaxScene3dSteps = 2.0e6;

/// Normal force-deflection law of the lumped lateral contact stiffness (paper eq. 1, eq. 9).
struct ForceLawSpec {
  enum class Kind { kLinear, kQuadratic, kSpringDashpot, kTabulated };
  Kind kind = Kind::kLinear;
  double stiffness_N_per_m = 0.0;   ///< k of the linear and spring-dashpot laws [N/m].
  double quadratic_N_per_m2 = 0.0;  ///< k2 of F = k1*d + k2*d^2 [N/m^2] (k1 = stiffness).
  double damping_N_s_per_m = 0.0;   ///< c of F = k*d + c*dd/dt [N s/m].
  std::vector<std::pair<double, double>> table_m_N;  ///< (deflection [m], force [N]) points.
};

struct ContactParams {
  ForceLawSpec law;
  double mu_slide = 0.5;  ///< Inter-vehicle sliding friction coefficient [-] (paper eq. 2).
};

/// The tire-ground law ([tires] section; docs/tires.md). kCoulomb is the paper's (Table 1: an axle
/// grips with infinite lateral stiffness up to mu*W_axle, then slips at it); kBrush is the brush
/// model of analytic/brush_tire.h (Fiala's law with a relaxation length): slip angles, cornering
/// force, steering.
struct TireParams {
  enum class Model { kCoulomb, kBrush };
  Model model = Model::kCoulomb;
  double mu = 0.6;  ///< Tire-ground friction coefficient [-] (paper eq. 4; 0 turns tires off).
  /// Brush: cornering stiffness per unit axle load, C_alpha / N [1/rad] (estimate, docs/tires.md).
  double cornering_coefficient_per_rad = 10.0;
  /// Brush: relaxation length of the lateral deflection [m] (estimate, docs/tires.md).
  double relaxation_length_m = 0.5;
  /// Brush: damping ratio of an axle's lateral tire spring at standstill, faded out linearly up to
  /// damping_fade_speed_mps [-] (estimate, docs/tires.md).
  double standstill_damping_ratio = 0.5;
  double damping_fade_speed_mps = 2.0;  ///< Speed where the standstill damping is gone [m/s].
  /// Rolling resistance of a car that coasts in a run to rest (no driver section), c_rr [-]
  /// (estimate, docs/tires.md).
  double rolling_resistance = 0.012;
  bool Brush() const { return model == Model::kBrush; }
};

/// Measured values of a staged test, each optional (paper Table 3, Table 4).
struct MeasuredValues {
  std::optional<double> damage_length_m;  ///< Damage length on the target [m].
  std::optional<double> patch_width_m;    ///< Contact-patch width on the bullet bumper [m].
  std::optional<double> duration_s;       ///< Pulse duration, Table 3 dt [s].
  std::optional<double> peak_ax_g;        ///< Peak target a_x [g].
  std::optional<double> peak_ay_g;        ///< Peak target a_y [g], signed.
  std::optional<double> delta_v_mps;      ///< Target delta-V [m/s].
  std::optional<double> bullet_fx_N;      ///< Table 4 peak bumper force on the bullet, x [N].
  std::optional<double> bullet_fy_N;      ///< Table 4, bullet y [N].
  std::optional<double> target_fx_N;      ///< Table 4, target x [N].
  std::optional<double> target_fy_N;      ///< Table 4, target y [N].
  std::optional<double> crush_depth_m;    ///< Residual crush depth on the target [m].

  /// Inter-vehicular sliding distance = damage length - patch width [m], when both are known.
  std::optional<double> SlidingDistance_m() const {
    if (!damage_length_m || !patch_width_m) return std::nullopt;
    return *damage_length_m - *patch_width_m;
  }
};

/// How long before first contact a case's run starts unless it says otherwise [s] (docs/model.md
/// "The approach"): long enough for a lane change and a driver's reaction before the contact.
inline constexpr double kCaseStartBeforeContact_s = 1.5;

struct SolverParams {
  double end_time_s = 6.0;      ///< Largest simulated time after first contact [s].
  double rel_tolerance = 1e-7;  ///< Relative local error tolerance of the adaptive integrator [-].
  double abs_tolerance = 1e-9;  ///< Absolute local error tolerance [state units].
  double max_step_s = 0.02;     ///< Largest integration step [s].
  double output_hz = 1000.0;    ///< Sampling rate of the recorded time history [Hz].
  double filter_hz = 40.0;      ///< Cut-off of the zero-phase Butterworth filter [Hz].
  double separation_hold_s = 0.3;  ///< Run ends this long after separation [s].
  int max_steps = 200000;          ///< Step limit; reaching it is reported in the summary.
  /// Continue after separation until both vehicles are at rest (docs/model.md "Run to rest"); the
  /// separation hold then does not end the run.
  bool run_to_rest = false;
  /// A run to rest ends this long after separation if the vehicles still move [s]
  /// (end_reason "time limit"; not a failure).
  double rest_time_limit_s = 30.0;
  /// The run starts this long before first contact [s] (docs/model.md "The approach"): each car's
  /// motion before t = 0 on its tires and driver inputs, found so that the contact still happens
  /// at the stated point, headings and speeds. 0: the run starts at first contact.
  double start_before_contact_s = 0.0;
  /// The longest run the settings allow [s]: the approach, end_time_s, and the rest time limit in
  /// a run to rest.
  double LongestRun_s() const {
    return start_before_contact_s + end_time_s + (run_to_rest ? rest_time_limit_s : 0.0);
  }
};

/// Settings of the Bullet 3-D scene ([scene3d] section; scenes/ reads them).
struct Scene3dParams {
  /// kRigid: suspension so stiff that roll and pitch stay below 0.1 deg (the planar model's
  /// flat-riding bodies); kSuspension: the car-like suspension of the scene's [suspension] section
  /// (Scenario::suspension), which lets the bodies roll and pitch.
  enum class Mode { kRigid, kSuspension };
  Mode mode = Mode::kRigid;
  double rigid_frequency_hz = 15.0;  ///< Heave natural frequency, rigid mode [Hz].
  double rigid_damping_ratio = 0.7;  ///< Suspension damping ratio, rigid mode [-].
  double time_step_s = 0.0005;       ///< Fixed Bullet step [s] (a divisor of 1/output_hz).
  /// Natural frequency of the regularised stick (tangential spring against the pair's effective
  /// mass) [Hz]; its period must span many steps.
  double stick_frequency_hz = 40.0;
  double stick_damping_ratio = 1.0;  ///< Damping ratio of the regularised stick [-].
};

/// The EDSMAC-style crush contact model ([smac] section; analytic/smac_contact.h; the public
/// description is docs/smac-notes.md). Every value comes from the scene file; `given`
/// is false when the scene has no [smac] section (the model then cannot run).
struct SmacParams {
  bool given = false;                  ///< The scene holds a [smac] section.
  double ray_spacing_rad = 0.0;        ///< Angle between the outline rays from each CG [rad].
  double bullet_kv_N_per_m2 = 0.0;     ///< Bullet crush stiffness Kv (force/width/crush) [N/m^2].
  double target_kv_N_per_m2 = 0.0;     ///< Target crush stiffness Kv [N/m^2].
  double mu = 0.0;                     ///< Inter-vehicle friction AMU [-].
  double zetav_mps = 0.0;              ///< Sliding speed ZETAV below which friction ramps [m/s].
  double restitution_c0 = 0.0;         ///< e(d) = C0 - C1*d + C2*d^2: C0 [-].
  double restitution_c1_per_m = 0.0;   ///< C1 [1/m].
  double restitution_c2_per_m2 = 0.0;  ///< C2 [1/m^2].
  double collision_step_s = 0.0;       ///< Largest integration step while in contact, DTCOLL [s].
  /// The bullet's rays sample the interface (SMAC's sweep about V1's CG with V1 = bullet);
  /// false: the target's rays do.
  bool bullet_rays_sample_interface = false;
};

/// Model extensions the discrepancy workflow may name ([effects] section; docs/measured-data.md
/// "The effects"). Each is off at its default; analytic/planar_dynamics applies them to the spring
/// contact model.
struct EffectsParams {
  /// rolling_resistance: longitudinal tire force -c_rr*W*sign(u), static at rest [-] (0: off).
  double rolling_resistance_c_rr = 0.0;
  /// contact_damping: c of F_n = k*d + c*dd/dt [N s/m] (0: off).
  double contact_damping_N_s_per_m = 0.0;
  /// progressive_stiffness: k2 of F_n = k1*d + k2*d^2, k1 = the contact stiffness [N/m^2] (0: off).
  double progressive_k2_N_per_m2 = 0.0;
  /// contact_hysteresis: unloading slope over loading slope k_u/k [-] (0: off; else > 1).
  double hysteresis_ku_over_k = 0.0;
  /// sprung_mass_compliance: lateral natural frequency of body on wheels [Hz] (0: off).
  double sprung_frequency_hz = 0.0;
  /// sprung_mass_compliance: damping ratio of body on wheels [-].
  double sprung_damping_ratio = 0.3;
  /// body_roll: each body rolls on the [suspension] section's roll stiffness
  /// (analytic/body_roll.h).
  bool body_roll = false;
  /// Generic force terms (core/generic_terms.h): what the diagnosis discovers; any run applies
  /// them.
  std::vector<GenericTerm> terms;
  // Effects outside the diagnosis library (synth's truths; docs/diagnosis.md "Proof outside the
  // library"), each off at 0 (analytic/generic_force_terms.h):
  /// A braked target: Coulomb longitudinal tire force -mu_b*W*sign(u) on the target [-].
  double braked_target_mu = 0.0;
  /// Tires with a cornering stiffness C = coefficient * axle load instead of grip up to the
  /// Coulomb limit (both vehicles; still capped at mu*W_axle) [1/rad].
  double cornering_coefficient_per_rad = 0.0;
  /// Inter-vehicle friction that grows with the sliding speed: mu*(1 + slope*|v_s|) [s/m].
  double friction_speed_slope_s_per_m = 0.0;

  bool RollingOn() const { return rolling_resistance_c_rr > 0.0; }
  bool DampingOn() const { return contact_damping_N_s_per_m > 0.0; }
  bool ProgressiveOn() const { return progressive_k2_N_per_m2 != 0.0; }
  bool HysteresisOn() const { return hysteresis_ku_over_k > 1.0; }
  bool SprungOn() const { return sprung_frequency_hz > 0.0; }
  bool BodyRollOn() const { return body_roll; }
  /// Any effect that changes the normal force law.
  bool ContactLawOn() const { return DampingOn() || ProgressiveOn() || HysteresisOn(); }
  /// Any of the diagnosis library's six effects.
  bool AnyLibraryOn() const { return RollingOn() || ContactLawOn() || SprungOn() || BodyRollOn(); }
  bool TermsOn() const { return !terms.empty(); }
  bool BrakedTargetOn() const { return braked_target_mu > 0.0; }
  bool CorneringOn() const { return cornering_coefficient_per_rad > 0.0; }
  bool FrictionSpeedOn() const { return friction_speed_slope_s_per_m != 0.0; }
  /// Any force beyond the library's effects (generic terms or a truth effect).
  bool ExtraForcesOn() const {
    return TermsOn() || BrakedTargetOn() || CorneringOn() || FrictionSpeedOn();
  }
  bool AnyOn() const {
    return RollingOn() || ContactLawOn() || SprungOn() || BodyRollOn() || ExtraForcesOn();
  }
};

/// One uncertain input of a scene's [uncertainty] section (docs/measured-data.md "Uncertainty"):
/// the range the studies draw it from (reconstruct) or move it to (sensitivity). Keyed by the
/// input's --set path; every bound is SI.
struct UncertainRange {
  enum class Form {
    kInterval,   ///< [lo, hi] as written: `"impact.approach_angle_deg" = [10.0, 20.0]`.
    kPlusMinus,  ///< The scene's value + [lo, hi] with lo = -hi: `{ plus_minus = 0.1 }`.
    kFraction,   ///< The scene's value * [lo, hi] with lo = 1 - f: `{ plus_minus_percent = 5 }`.
  };
  Form form = Form::kInterval;
  double lo = 0.0;             ///< Lower bound (interval), offset (plus-minus) or factor [SI or -].
  double hi = 0.0;             ///< Upper bound, offset or factor [SI or -].
  std::string written;         ///< The key and value as written, for messages and provenance.
  std::string origin;          ///< File (or flag) the range came from.
  bool from_defaults = false;  ///< Came from the defaults file, not the scene or a flag.
  /// How the studies draw within [Low, High] (docs/measured-data.md "Uncertainty"): uniform, or a
  /// normal of `mean` and `sd` truncated to those bounds (`mean` nan: the scene's value) [SI].
  enum class Distribution { kUniform, kNormal };
  Distribution distribution = Distribution::kUniform;
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< kNormal: mean [SI] (nan: scene's).
  double sd = 0.0;                                         ///< kNormal: standard deviation [SI].
  /// Lowest and highest value around the scene's `value` [SI].
  double Low(double value) const {
    return form == Form::kInterval ? lo : form == Form::kPlusMinus ? value + lo : value * lo;
  }
  double High(double value) const {
    return form == Form::kInterval ? hi : form == Form::kPlusMinus ? value + hi : value * hi;
  }
};

/// The correlation of two inputs of [uncertainty] (by input path, e.g. "bullet.mass"), in [-1, 1].
struct UncertainCorrelation {
  std::string a, b;
  double rho = 0.0;
  std::string written;  ///< As written, for messages and provenance.
};

/// The [uncertainty] section after the defaults file it names and the scene's own keys.
struct UncertaintyParams {
  /// By input path without unit suffix, e.g. "impact.approach_angle", "bullet.mass".
  std::map<std::string, UncertainRange, std::less<>> inputs;
  std::string defaults_file;  ///< The defaults file the scene named ("" for none).
  /// Correlations between the drawn inputs (a Gaussian copula; uncertainty_section.h).
  std::vector<UncertainCorrelation> correlations;
};

/// The impulse-momentum model's inputs, section [impulse] (docs/impulse-model.md).
struct ImpulseParams {
  /// Impulse-ratio mode: kSliding, |P_t/P_n| = mu unless a smaller ratio already stops the
  /// tangential slip; kSticking, the ratio that stops it, whatever its size.
  enum class RatioMode { kSliding, kSticking };
  double restitution = 0.0;  ///< Normal restitution e at the impulse centre [-].
  RatioMode ratio_mode = RatioMode::kSliding;
  /// Inter-vehicle friction bounding the sliding ratio [-]; unset: contact.mu_slide.
  std::optional<double> mu;
  double Mu(double mu_slide) const { return mu ? *mu : mu_slide; }
};

struct Scenario {
  std::string id;           ///< Short name, e.g. "O3".
  std::string title;        ///< Free text.
  std::string source_file;  ///< Scene file path.
  VehicleParams bullet;
  VehicleParams target;
  /// Offset of the bullet's striking corner [m]: (outward along x, outboard along y), e.g. the
  /// M-series instrumented corner (0.20, 0.20).
  std::array<double, 2> bullet_corner_offset_m{0.0, 0.0};
  ImpactConfig impact;
  ContactParams contact;
  TireParams tires;
  MeasuredValues measured;
  SolverParams solver;
  Scene3dParams scene3d;
  SuspensionParams suspension;  ///< [suspension]: core/suspension_section.h
  SmacParams smac;
  EffectsParams effects;
  UncertaintyParams uncertainty;
  ImpulseParams impulse;
  EvidenceParams evidence;     ///< [evidence]: core/evidence_section.h.
  DriverInputs bullet_driver;  ///< [bullet.driver] (core/driver_inputs.h)
  DriverInputs target_driver;  ///< [target.driver]
  /// [braking_question]: core/braking_question_section.h
  BrakingQuestion braking_question;
  /// The driver inputs of vehicle 0 (bullet) or 1 (target).
  const DriverInputs& Driver(int vehicle) const {
    return vehicle == 0 ? bullet_driver : target_driver;
  }
};

}  // namespace sideswipe::core
