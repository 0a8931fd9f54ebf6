// Right-hand side of the planar model for one discrete mode (axle states and contact state): the
// contact force from the force law and stick-slip friction, each vehicle's Table 1 solve, the
// stick force that holds the relative tangential velocity at zero, and the event functions whose
// sign change ends the mode. Newton's third law couples the vehicles (docs/model.md, eq. 3):
//   on the target (target frame, at P):   F_t = (F_tan, sigma*F_n)
//   on the bullet (bullet frame, at C):   F_b = -R(theta)^T F_t
// Second contact model (ContactModel::kSmac): the EDSMAC-style crush contact of smac_contact.h
// replaces the spring and the stick-slip friction; tires, axle modes and their events are shared.
// It has no stick: its friction ramps in below ZETAV, and the contact mode only labels whether the
// mean sliding speed is above ZETAV (kSlide*) or below (kStuck, "common velocity" within ZETAV).
// Its crush memory changes only through CommitStep, after each accepted step.
// Effects (core::EffectsParams; docs/measured-data.md "The effects"): rolling resistance (a
// longitudinal mode per vehicle, rolling_resistance.h) and the body-on-wheels lateral model
// (sprung_mass.h; states 12-15: e and de/dt of the bullet, then the target) act in both contact
// models; the contact-law effects (damping, progressive stiffness, hysteresis) are terms of the
// spring contact's ContactLaw (contact_law.h; its deepest overlap is memory committed like the
// crush) and the crush contact refuses them. With no effect on, the states 12-15 stay zero and
// every value equals the base model's. Body roll (body_roll.h; effects.body_roll) uses the same
// states 12-15 for the roll angle and rate (phi, dphi/dt) of bullet and target: it refuses the
// sprung-mass effect, the other model of the body's give on its wheels.
// Every wrench on a body (contact, and any further generic term) meets the vehicles' solve in one
// place, RespondToWrenches.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>

#include "analytic/body_roll.h"
#include "analytic/brush_tire.h"
#include "analytic/contact_geometry.h"
#include "analytic/contact_law.h"
#include "analytic/generic_force_terms.h"
#include "analytic/outline_contact.h"
#include "analytic/rolling_resistance.h"
#include "analytic/smac_contact.h"
#include "analytic/sprung_mass.h"
#include "analytic/stick_slip_friction.h"
#include "analytic/tire_axle.h"
#include "core/scenario.h"

namespace sideswipe::analytic {

/// bullet (x, y, psi, u, v, r), target (same), then the body offsets (e, de/dt) of bullet, target
/// (body roll: the roll angles and rates (phi, dphi/dt)), then the brush tires' lateral deflections
/// (bullet front, rear, target front, rear; brush_tire.h; zero with the Coulomb tires); then the
/// run's bookkeeping, integrated with the rest but outside the error norm and read by nothing in
/// the dynamics: the work the bodies did on the contact, on the tires and on the generic terms
/// (docs/model.md "The energy budget") and the contact's impulse on the target (inertial x, y).
inline constexpr int kDynamicStateSize = 20;  ///< The states the dynamics depend on.
inline constexpr int kRigidStateSize = 12;    ///< States of the rigid-body model (no body offsets).
inline constexpr int kBodyStateSize = 16;     ///< ... with the body offsets or roll.
inline constexpr int kContactWorkIndex = 20;  ///< Work done on the contact [J].
inline constexpr int kTireWorkIndex = 21;     ///< Work done on the tires [J].
inline constexpr int kOtherWorkIndex = 22;    ///< Work done on the generic terms [J].
inline constexpr int kImpulseIndex = 23;      ///< Contact impulse on the target, x then y [N s].
/// A second contact's impulse on the car whose side it strikes, x then y [N s].
/// Second contacts held at once beside the first pair.
inline constexpr int kMaxSecondContacts = 2;
inline constexpr int kSecondImpulseIndex = 25;  ///< Slot i's impulse at 25 + 2 i.
inline constexpr int kStateSize = kSecondImpulseIndex + 2 * kMaxSecondContacts;
/// Index of the tire deflection of `vehicle`'s `axle` (0 front, 1 rear).
inline constexpr int DeflectionIndex(int vehicle, int axle) {
  return kBodyStateSize + 2 * vehicle + axle;
}
using PlanarState = Eigen::Matrix<double, kStateSize, 1>;

/// How deep a corner must enter the other car's outline to count as a second contact [m]: one
/// millimetre, far above the event location's error and far below any damage a contact leaves.
inline constexpr double kSecondContactDepth_m = 1e-3;

/// Which contact model couples the vehicles.
enum class ContactModel {
  kSpring,  ///< The paper's force law with stick-slip friction (docs/model.md).
  kSmac,    ///< The EDSMAC-style crush contact (smac_contact.h).
};

enum class ContactMode { kOpen, kSlidePositive, kSlideNegative, kStuck, kEnded };

inline bool IsActive(ContactMode m) {
  return m == ContactMode::kSlidePositive || m == ContactMode::kSlideNegative ||
         m == ContactMode::kStuck;
}

/// Longitudinal state of one axle under driver inputs (docs/driver-inputs.md): rolling (free, or
/// driven), braked at the demand, sliding (its wheels locked: mu times its load along its sliding
/// velocity), or held (the vehicle at rest on static friction; both axles together).
enum class TireMode { kRolling = 0, kBraked, kSliding, kHeld };

/// A second contact (docs/model.md "Contact episodes"): a corner of one car against a side of the
/// other, beside the first pair. Its normal force is the scene's contact law (spring, without
/// memory); its friction is Coulomb's at mu_slide, made linear below kSecondFrictionSpeed_mps so
/// that it needs no stick mode of its own.
struct SecondContact {
  bool active = false;
  int corner_vehicle = 1;  ///< Whose corner: 0 bullet, 1 target (the other owns the side).
  int corner = 0;          ///< VehicleOutline::Corner index.
  /// The pair in the corner owner's and the side owner's frames (contact_geometry.h with the
  /// corner owner in the bullet's place).
  ContactPairGeometry geometry;
  bool operator==(const SecondContact&) const = default;
};

/// Slip speed below which a second contact's friction falls linearly to zero [m/s]: 5 cm/s, where
/// a 1000 kg pair under 5 kN of normal force takes 0.02 s to lose it, slow enough for the error
/// control and far below the slip speeds of a corner sweeping along a side.
inline constexpr double kSecondFrictionSpeed_mps = 0.05;

/// Discrete state of the run: [vehicle 0 bullet, 1 target][axle 0 front, 1 rear], and the contact.
struct PlanarMode {
  std::array<std::array<AxleMode, 2>, 2> axle{};
  /// Longitudinal axle states (all kRolling without driver inputs).
  std::array<std::array<TireMode, 2>, 2> tire{};
  /// Direction of travel a braked vehicle's brakes oppose (+1 forward, -1 backward).
  std::array<int, 2> travel{1, 1};
  /// Driver-input window per vehicle: 0 before start_s, 1 inside, 2 after end_s.
  std::array<int, 2> driver_phase{0, 0};
  ContactMode contact = ContactMode::kOpen;
  /// Longitudinal tire mode per vehicle (kFree unless rolling resistance is on).
  std::array<RollMode, 2> roll{RollMode::kFree, RollMode::kFree};
  /// Hysteresis: the contact unloads (or reloads) along the line below the deepest overlap.
  bool unloading = false;
  /// Second contacts beside the first pair.
  std::array<SecondContact, kMaxSecondContacts> second{};
  bool operator==(const PlanarMode&) const = default;
};

/// Indices of the event functions. Each is positive while its part of the mode stays valid.
enum EventIndex : int {
  kBulletFront = 0,
  kBulletRear,
  kTargetFront,
  kTargetRear,
  kFriction,    ///< sliding: slip velocity along the slide; stuck: stick margin
  kActivation,  ///< active: unclamped normal force; open: minus the re-contact measure
  kSideEnds,    ///< distance of the corner from the nearer end of the side
  kBulletRoll,  ///< rolling: speed along the roll; at rest: holding margin c_rr*W - |F_x|
  kTargetRoll,
  kOverlapPeak,  ///< hysteresis: loading: overlap rate; unloading: d_max - d (reloaded past d_max)
  // Driver inputs (docs/driver-inputs.md); 1 without them.
  kBulletFrontTire,  ///< braked: mu*N - |X| (locks below 0); sliding: B - mu*N*|cos| (unlocks)
  kBulletRearTire,
  kTargetFrontTire,
  kTargetRearTire,
  kBulletStop,  ///< braked and moving: travel*u (stops at 0); held: the holding margin
  kTargetStop,
  kBulletDriver,  ///< time to the next edge of the driver-input window
  kTargetDriver,
  /// The least clearance of a corner from the other car's outline, leaving out the striking corner
  /// while its contact model holds it, plus kSecondContactDepth_m: a second contact below 0.
  kOutlineTouch,
  /// A second contact: min(overlap, distance of its corner from the nearer end of its side); it
  /// ends below 0 (1 without one). One per slot.
  kSecondContactEnds,
  kSecondContactEnds2,
  kEventCount
};

/// One vehicle's response: the Table 1 solve plus the effects. ax/ay are the accelerometer on the
/// body (with the sprung-mass effect: on the sprung body).
struct VehicleResponse : AxleResponse {
  double u_dot_mps2 = 0.0;       ///< du/dt of the wheels' frame [m/s^2].
  double e_ddot_mps2 = 0.0;      ///< d2e/dt2 of the body offset [m/s^2].
  double rolling_force_N = 0.0;  ///< Longitudinal tire force (at rest: what holds it) [N].
  /// Driver inputs: longitudinal force of each axle, body x [N], and what the events need.
  std::array<double, 2> axle_fx_N{0.0, 0.0};
  std::array<double, 2> axle_load_N{0.0, 0.0};      ///< Vertical load of each axle [N].
  std::array<double, 2> lateral_limit_N{0.0, 0.0};  ///< What the friction circle leaves [N].
  std::array<double, 2> tire_event{1.0, 1.0};       ///< kBulletFrontTire.. of this vehicle.
  double stop_event = 1.0;                          ///< kBulletStop of this vehicle.
  double hold_force_N = 0.0;  ///< Held: the brakes' share of the holding force.
  /// Brush tires: dy/dt of each axle's tread deflection [m/s], and the tires' total body-x force
  /// [N] (the steered wheel's lateral force has a body-x part).
  std::array<double, 2> deflection_rate_mps{0.0, 0.0};
  double tire_fx_N = 0.0;
  /// Power of the forces on the body (docs/model.md "The energy budget"): of the contact, of the
  /// tires (both axles' lateral and longitudinal forces and the rolling resistance) and of the
  /// generic terms [W].
  double contact_power_W = 0.0;
  double tire_power_W = 0.0;
  double other_power_W = 0.0;
  /// Longitudinal force of all the tires, body x [N] (brush treads, brakes, drive, rolling
  /// resistance).
  double tire_x_force_N = 0.0;
  /// The contact's force on the body, body x and y [N] (the impulse bookkeeping).
  double contact_fx_N = 0.0, contact_fy_N = 0.0;
};

/// Brush tires: both axles' forces in the body frame and their deflection rates.
struct BrushAxleForces {
  std::array<AxleLateral, 2> lateral;  ///< Body-y force of each axle (never a grip).
  double fx_N = 0.0;                   ///< Total body-x force of both axles [N].
  std::array<double, 2> deflection_rate_mps{0.0, 0.0};
};

/// Everything known at one (state, mode).
struct PlanarEvaluation {
  PlanarState derivative;
  std::array<VehicleResponse, 2> vehicle;  ///< bullet, target
  ContactKinematics kin;
  double normal_N = 0.0;            ///< Normal force on the target, >= 0 [N].
  double raw_normal_N = 0.0;        ///< Force law's value before clamping [N].
  double tangent_N = 0.0;           ///< Tangential force on the target, target x [N].
  double contact_position_m = 0.0;  ///< Contact position along the side, target x [m].
  double contact_overlap_m = 0.0;   ///< Overlap (spring: d_lat; crush: largest ray overlap) [m].
  ContactHeight height;             ///< Contact height and trace drop (body roll; else zero).
  /// A second contact: its kinematics (in the pair's frames), its normal force [N] and its force
  /// on the car whose side it strikes, inertial [N].
  std::array<ContactKinematics, kMaxSecondContacts> second_kin;
  std::array<double, kMaxSecondContacts> second_normal_N{};
  std::array<core::PlanarVector, kMaxSecondContacts> second_force_N;
  std::array<double, kEventCount> event{};
};

/// The two bodies as the contact sees them: moved along body y by `offset_m` (the sprung-mass
/// offset e, or the roll's (h_c - h_rc) sin(phi) at the contact height), with their rates.
struct ContactFrames {
  PlanarBodyState bullet, target;
  std::array<double, 2> offset_m{0.0, 0.0};    ///< Lateral shift at the contact [m].
  std::array<double, 2> roll_arm_m{0.0, 0.0};  ///< Body roll: (h_c - h_rc) cos(phi) [m].
  ContactHeight height;
  /// A second contact's wrenches on the bullet and the target (zero without one).
  std::array<BodyWrench, 2> second_on;
};

/// The fixed parts of a run: vehicles, contact pair, laws.
class PlanarDynamics {
 public:
  PlanarDynamics(const core::Scenario& scenario, const ContactPairGeometry& geometry,
                 ContactModel model = ContactModel::kSpring);

  /// Evaluates the model at `state` in `mode` at time `t_s` (the driver inputs vary in time).
  PlanarEvaluation Evaluate(const PlanarState& state, const PlanarMode& mode, double t_s) const;
  /// The driver inputs of `vehicle` (core/driver_inputs.h).
  const core::DriverInputs& driver(int vehicle) const { return driver_[vehicle]; }
  /// `vehicle` has driver inputs.
  bool DriverOn(int vehicle) const { return driver_[vehicle].Any(); }

  const AxleModel& axle_model(int vehicle) const { return axle_model_[vehicle]; }
  /// The axle loads of `vehicle` at `state` under a total longitudinal tire force `tire_fx_N`
  /// (body x, positive forward) [N]: the static loads moved by every load transfer the model has.
  /// The one place where loads are computed; the friction circles of the axle solve scale with
  /// them (tire_axle.h). A further transfer (roll, lateral) belongs here.
  AxleLoads AxleLoadsAt(int vehicle, const PlanarState& state, double tire_fx_N) const;
  const ContactPairGeometry& geometry() const { return geometry_; }
  const std::array<VehicleOutline, 2>& outlines() const { return outline_; }
  /// The outline event leaves the striking corner out for the whole run (the impulse model's
  /// run-out, whose contact has ended by assumption: its re-entry is a check, not an event).
  void LeaveStrikingCornerOut() { striking_corner_always_out_ = true; }
  /// No outline event at all (kOutlineTouch stays positive).
  void TurnOutlineEventOff() { outline_event_ = false; }
  /// The striking corner's clearance from the target's outline at `state` [m].
  double StrikingCornerClearance_m(const PlanarState& state) const;
  /// The corner nearest to entering the other car, of those no contact holds in `mode`.
  CornerTouch NearestTouch(const PlanarState& state, const PlanarMode& mode) const;
  /// The second contact that `touch` starts: the corner against the side it entered. Throws
  /// core::ModelError (with `t_s`) when the model cannot apply it (a front or rear face, no free
  /// slot, the impulse model's run-out).
  SecondContact StartSecondContact(const CornerTouch& touch, const PlanarState& state,
                                   const PlanarMode& mode, double t_s) const;
  /// A second contact's kinematics at `state` (the corner owner in the bullet's place).
  ContactKinematics SecondKinematics(const PlanarState& state, const SecondContact& second) const;

 private:
  /// The second contact of `mode` at `state`: its wrenches into `frames`, its kinematics, force
  /// and event into `e`.
  void AddSecondContact(const PlanarState& state, const PlanarMode& mode, ContactFrames& frames,
                        PlanarEvaluation& e) const;
  void AddSecondContactIn(int slot, const PlanarState& state, const SecondContact& second,
                          ContactFrames& frames, PlanarEvaluation& e) const;

 public:
  /// The bullet's outline corner that the contact pair's striking corner stands at.
  int striking_corner() const { return striking_corner_; }
  const StickSlipFriction& friction() const { return friction_; }
  const ContactLaw& contact_law() const { return contact_law_; }
  ContactModel contact_model() const { return smac_ ? ContactModel::kSmac : ContactModel::kSpring; }
  /// The crush contact (nullptr for the spring model).
  const SmacContact* smac() const { return smac_.get(); }
  /// Commits the contact's memory (the crush, or the contact law's deepest overlap) at `state`
  /// after an accepted step; no-op when the contact has none.
  void CommitStep(const PlanarState& state);
  /// The model keeps memory that CommitStep updates (crush or hysteresis).
  bool HasMemory() const { return smac_ != nullptr || contact_law_.HasMemory(); }
  /// The effects in force (the crush contact refuses the contact-law ones).
  const core::EffectsParams& effects() const { return effects_; }
  /// Static rolling-resistance limit c_rr*W of `vehicle` [N].
  double rolling_limit_N(int vehicle) const { return rolling_limit_N_[vehicle]; }
  /// Deepest overlap so far (hysteresis memory) [m].
  double max_overlap_m() const { return contact_law_.max_overlap_m(); }
  /// State components the integrator's error norm counts (12 without body offsets or roll, all
  /// with the brush tires).
  int NormSize() const {
    if (brush_) return kDynamicStateSize;
    return effects_.SprungOn() || effects_.BodyRollOn() ? kBodyStateSize : kRigidStateSize;
  }
  /// The brush tires are on (core::TireParams::kBrush).
  bool brush() const { return brush_; }
  /// `vehicle` rolls against a rolling resistance (the effect, or a coasting car's in a run to
  /// rest).
  bool RollingOn(int vehicle) const { return rolling_limit_N_[vehicle] > 0.0; }
  /// The energy the brush tires' treads store at `state` (static loads; 0 with Coulomb tires) [J].
  double TireEnergy_J(const PlanarState& state) const;
  /// The brush axles of `vehicle` at `state` and time `t_s`: `limit_N` is each axle's lateral
  /// friction limit, `wheel_fx_N` each axle's longitudinal force along its wheel, `sliding` the
  /// axles whose wheels are locked (their `slide_fy_N` body-y force is taken as it is).
  BrushAxleForces BrushAxles(int vehicle, const PlanarState& state, double t_s,
                             const std::array<double, 2>& limit_N,
                             const std::array<double, 2>& wheel_fx_N,
                             const std::array<bool, 2>& sliding = {false, false},
                             const std::array<double, 2>& slide_fy_N = {0.0, 0.0}) const;
  /// The roll constants of `vehicle` (body roll on).
  const BodyRollModel& roll_model(int vehicle) const { return roll_[vehicle]; }
  /// The bodies as the contact sees them at `state`.
  ContactFrames Frames(const PlanarState& state) const;

  static PlanarBodyState Body(const PlanarState& s, int vehicle) {
    const int o = 6 * vehicle;
    return {s[o], s[o + 1], s[o + 2], s[o + 3], s[o + 4], s[o + 5]};
  }
  /// The body of `vehicle` (moved by its offset e along body y, sprung_mass.h), as the contact sees
  /// it: position X + R(psi)(0, e), velocity (u - r*e, v + de/dt).
  static PlanarBodyState ContactBody(const PlanarState& s, int vehicle) {
    PlanarBodyState b = Body(s, vehicle);
    const double e = s[kRigidStateSize + 2 * vehicle],
                 e_rate = s[kRigidStateSize + 2 * vehicle + 1];
    b.x_m -= std::sin(b.psi_rad) * e;
    b.y_m += std::cos(b.psi_rad) * e;
    b.u_mps -= b.r_radps * e;
    b.v_mps += e_rate;
    return b;
  }

 private:
  /// Both vehicles' responses to a tangential force `tangent_N` on the target.
  void Respond(const PlanarState& state, const PlanarMode& mode, double t_s,
               const ContactFrames& frames, const ContactKinematics& kin, double normal_N,
               double tangent_N, std::array<VehicleResponse, 2>& out) const;
  /// Both vehicles' responses to the given contact wrenches (each in its own body frame).
  void RespondToWrenches(const PlanarState& state, const PlanarMode& mode, double t_s,
                         const ContactFrames& frames, const BodyWrench& on_bullet,
                         const BodyWrench& on_target, std::array<VehicleResponse, 2>& out) const;
  /// One vehicle's response to its wrench (about its body CG), with the effects; `offset_m` is the
  /// contact frame's shift, `contact_roll_Nm` the contact's roll moment (body roll).
  VehicleResponse SolveVehicle(int vehicle, const PlanarState& state, const PlanarMode& mode,
                               double t_s, const BodyWrench& wrench, double offset_m,
                               double contact_roll_Nm) const;
  /// The same with driver inputs: the longitudinal axle forces, the loads they transfer, the
  /// friction circles, then the Table 1 solve with what the circles leave (docs/driver-inputs.md).
  /// Driver inputs and body roll are not combined (models::RequireCanRun refuses the pair).
  VehicleResponse SolveDrivenVehicle(int vehicle, const PlanarState& state, const PlanarMode& mode,
                                     double t_s, const BodyWrench& wrench) const;
  /// State derivative and the tire events of `e.vehicle`.
  void FinishVehicles(const PlanarState& state, const PlanarMode& mode, double t_s,
                      const HeadingTrig& trig, PlanarEvaluation& e) const;
  PlanarEvaluation EvaluateSmac(const PlanarState& state, const PlanarMode& mode, double t_s) const;
  /// What the generic terms' roll features read at `state` (zero without body roll).
  RollInputs RollTermInputs(const PlanarState& state, const ContactFrames& frames) const;

  std::array<AxleModel, 2> axle_model_;
  ContactPairGeometry geometry_;
  std::array<VehicleOutline, 2> outline_;  ///< The undeformed outlines (outline_contact.h).
  int striking_corner_ = 0;                ///< The outline corner at the striking corner.
  bool striking_corner_always_out_ = false;
  bool outline_event_ = true;
  StickSlipFriction friction_;
  ContactLaw contact_law_;
  std::unique_ptr<SmacContact> smac_;
  core::EffectsParams effects_;
  std::array<double, 2> rolling_limit_N_{0.0, 0.0};
  std::array<SprungMassModel, 2> sprung_{};
  std::array<BodyRollModel, 2> roll_{};
  double unrolled_height_m_ = 0.0;  ///< Body roll: the contact height of the unrolled bodies [m].
  ExtraForces extra_;  ///< Generic terms and the truth effects (generic_force_terms.h).
  std::array<core::DriverInputs, 2> driver_;
  bool brush_ = false;
  std::array<std::array<BrushAxle, 2>, 2> brush_axle_{};  ///< [vehicle][axle]
};

}  // namespace sideswipe::analytic
