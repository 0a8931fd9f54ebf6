// The planar model's run: adaptive Dormand-Prince steps in one discrete mode at a time; after each
// accepted step the event functions of planar_dynamics are checked for a sign change, the earliest
// root is located on the dense output (Illinois regula falsi, illinois.h), the step is cut there,
// the mode switches (and is made consistent: a gripping axle that would need more than its limit
// slips, a stuck contact that would need more than mu_slide*F_n slides) and integration restarts.
// The recorded time history is sampled from the dense output at the output rate
// (PlanarOptions::recording: stored, only reduced for the summary as the run goes, or not sampled
// at all). Crush model: after every accepted step (and at every located event) the crush memory is
// committed
// (PlanarDynamics::CommitStep) and the step is limited to the collision step while in contact
// (EDSMAC's DTCOLL); the crush profiles are copied into the trajectory at the end. Effects
// (planar_dynamics.h): each vehicle's rolling mode switches on the kBulletRoll/kTargetRoll events
// (rolling to rest when u reaches zero, rest to rolling when the holding force reaches c_rr*W); the
// hysteresis memory is committed like the crush, and its loading-to-unloading instant (overlap rate
// through zero) is a located event.
#include "analytic/planar_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "analytic/dormand_prince.h"
#include "analytic/illinois.h"
#include "analytic/impact_setup.h"
#include "analytic/outline_contact.h"
#include "analytic/planar_dynamics.h"
#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/trajectory_summary.h"

namespace sideswipe::analytic {
namespace {

using Integrator = DormandPrince<kStateSize>;

constexpr double kRootTimeTolerance_s = 1e-10;  // event location accuracy in time
constexpr int kMaxRootEvaluations = 100;        // event location budget
constexpr int kMaxModeIterations = 12;          // consistency passes after an event
constexpr double kNonFiniteStepShrink = 0.1;    // step factor after a trial step that overflowed
constexpr double kRestSpeed_mps = 1e-6;         // "at rest" for the end condition
/// "At rest" in a run to rest (docs/model.md "Run to rest"): every point of the car slower than
/// 1 cm/s. A car that slow against 0.012 g of rolling resistance stops within 0.1 s and 0.5 mm.
constexpr double kRunToRestSpeed_mps = 0.01;

const char* kVehicleName[2] = {"bullet", "target"};
const char* kAxleName[2] = {"front", "rear"};

/// Wraps the dynamics as f(t, y) for the integrator, in a fixed mode. The latest evaluation is
/// built in place (Evaluation converts to it inside emplace, so the copy elision of C++17 applies):
/// copying its 750 bytes at every stage was a measurable share of a run.
struct ModeRhs {
  struct Evaluation {
    const PlanarDynamics* dynamics;
    const PlanarMode* mode;
    double t;
    const PlanarState& y;
    operator PlanarEvaluation() const { return dynamics->Evaluate(y, *mode, t); }
  };
  const PlanarDynamics* dynamics;
  const PlanarMode* mode;
  std::optional<PlanarEvaluation> last;
  PlanarState operator()(double t, const PlanarState& y) {
    return last.emplace(Evaluation{dynamics, mode, t, y}).derivative;
  }
};

core::AxleState ToAxleState(AxleMode m) {
  return m == AxleMode::kGrip ? core::AxleState::kGrip : core::AxleState::kSlip;
}

core::ContactState ToContactState(ContactMode m) {
  switch (m) {
    case ContactMode::kSlidePositive:
    case ContactMode::kSlideNegative:
      return core::ContactState::kSliding;
    case ContactMode::kStuck:
      return core::ContactState::kStuck;
    default:
      return core::ContactState::kOpen;
  }
}

class PlanarRun {
 public:
  /// `in_contact` false: the vehicles leave an impulse at t = 0 and roll on their tires alone
  /// (SimulatePlanarFreeInto): the contact is ended from the start and every axle whose lateral
  /// velocity is not zero starts sliding against it.
  PlanarRun(const core::Scenario& scenario, const ImpactSetup& setup, const PlanarOptions& options,
            core::Trajectory& out, bool in_contact = true)
      : sc_(scenario),
        options_(options),
        dyn_(scenario, setup.geometry, options.contact_model),
        traj_(out) {
    y_.setZero();
    traj_.samples.clear();
    traj_.approach.clear();
    traj_.reduction.Clear();
    traj_.events.clear();
    traj_.contacts.clear();
    traj_.energy.reset();
    traj_.key = core::KeyInstants{};
    for (int v = 0; v < 2; ++v) {
      const PlanarBodyState& b = v == 0 ? setup.bullet : setup.target;
      y_.segment<6>(6 * v) << b.x_m, b.y_m, b.psi_rad, b.u_mps, b.v_mps, b.r_radps;
      v0_[v] = core::BodyToInertial(b.psi_rad, b.u_mps, b.v_mps);
      psi0_[v] = b.psi_rad;
      if (dyn_.RollingOn(v)) {
        mode_.roll[v] = b.u_mps > 0.0   ? RollMode::kForward
                        : b.u_mps < 0.0 ? RollMode::kBackward
                                        : RollMode::kRest;
      }
    }
    static_assert(std::tuple_size_v<decltype(setup.compliance_state)> ==
                  kDynamicStateSize - kRigidStateSize);
    for (int i = kRigidStateSize; i < kDynamicStateSize; ++i) {
      y_[i] = setup.compliance_state[i - kRigidStateSize];
    }
    const ContactKinematics kin =
        ComputeContactKinematics(setup.geometry, setup.bullet, setup.target);
    mode_.contact = kin.tangential_slip_mps > 0.0   ? ContactMode::kSlidePositive
                    : kin.tangential_slip_mps < 0.0 ? ContactMode::kSlideNegative
                                                    : ContactMode::kStuck;
    if (!options.refuse_second_contacts) dyn_.TurnOutlineEventOff();
    if (!in_contact) StartWithoutContact(setup);
    if (in_contact) OpenEpisode(0.0, kin);
    y_start_ = y_;
    for (int v = 0; v < 2; ++v) {
      if (!dyn_.DriverOn(v)) continue;
      mode_.driver_phase[v] = dyn_.driver(v).start_s <= 0.0 ? 1 : 0;
      if (mode_.driver_phase[v] == 1) StartDriver(v);
    }
    Resolve();
    traj_.model = dyn_.smac() ? "smac" : "spring";
    traj_.target_crush.clear();
    traj_.bullet_crush.clear();
    traj_.sample_hz = sc_.solver.output_hz;
    traj_.has_forces = options_.record_forces;
    traj_.has_pulse = true;
    const auto expected_samples =
        static_cast<std::size_t>(sc_.solver.LongestRun_s() * sc_.solver.output_hz) + 2;
    if (options_.recording == core::Recording::kSamples) traj_.samples.reserve(expected_samples);
    if (options_.recording == core::Recording::kSummary) {
      traj_.reduction.Reset(sc_.solver.output_hz, expected_samples);
    }
    traj_.key.min_position_m = traj_.key.max_position_m = kin.p_x_m;
  }

  void Run() {
    const core::SolverParams& sp = sc_.solver;
    double t = 0.0;
    PlanarEvaluation e0 = dyn_.Evaluate(y_, mode_, t_);
    double h = std::min(1e-3, sp.max_step_s);
    Record(0.0, y_, e0.derivative, &e0);
    next_sample_ = 1;
    Integrator::Step step;
    ModeRhs rhs{&dyn_, &mode_, {}};
    traj_.key.end_reason = "end time reached";
    while (true) {
      if (traj_.key.steps >= sp.max_steps) {
        // A run cut short is not a result (docs/model.md "Start, end, integration").
        std::ostringstream msg;
        msg << "planar model: the step limit solver.max_steps = " << sp.max_steps
            << " was reached at t = " << t << " s of end_time " << sp.end_time_s << " s (last step "
            << h << " s); raise solver.max_steps or shorten the run";
        throw core::ModelError(msg.str());
      }
      const double t_end = RunEnd_s();
      if (t >= t_end * (1.0 - 1e-12)) {
        if (sp.run_to_rest && traj_.key.separated && !IsActive(mode_.contact)) {
          traj_.key.end_reason = "time limit";
        }
        break;
      }
      h = std::min({h, sp.max_step_s, t_end - t});
      // Crush model: EDSMAC's collision step while the surfaces slide faster than ZETAV (the crush
      // grows); creeping below ZETAV, the error control alone sets the step.
      if (dyn_.smac() && IsActive(mode_.contact) && mode_.contact != ContactMode::kStuck) {
        h = std::min(h, dyn_.smac()->params().collision_step_s);
      }
      Integrator::Attempt(rhs, t, y_, e0.derivative, h, sp.rel_tolerance, sp.abs_tolerance, step,
                          dyn_.NormSize());
      if (!(step.error_norm <= 1.0)) {
        // A trial step that overflowed is rejected like any other, with a tenth of the step; a
        // state that stays non-finite ends in the step-size underflow below.
        h = std::isfinite(step.error_norm) ? Integrator::NextStep(h, step.error_norm)
                                           : kNonFiniteStepShrink * h;
        if (h < 1e-14) {
          throw core::ModelError("planar model: step size underflow at t = " + std::to_string(t) +
                                 " s");
        }
        continue;
      }
      ++traj_.key.steps;
      CheckFinite(t + h, step.y1);
      const PlanarEvaluation e1 = *rhs.last;  // stage 7 is evaluated at (t + h, y1)
      int first = -1;
      double t_event = t + h;
      for (int i = 0; i < kEventCount; ++i) {
        if (e0.event[i] > 0.0 && e1.event[i] <= 0.0) {
          const double root = LocateRoot(step, i, e0.event[i], e1.event[i]);
          if (first < 0 || root < t_event) {
            first = i;
            t_event = root;
          }
        }
      }
      h = Integrator::NextStep(h, step.error_norm);
      if (first < 0) {
        t = step.t0_s + step.h_s;
        t_ = t;
        EmitSamples(step, t);
        y_ = step.y1;
        e0 = e1;
        // The force is continuous across a commit (loading rays stay on p = Kv*delta), so the
        // last stage, evaluated before the commit, remains the next step's start.
        if (dyn_.HasMemory() && IsActive(mode_.contact)) dyn_.CommitStep(y_);
        Track(t, e0);
      } else {
        EmitSamples(step, t_event);
        t = t_event;
        t_ = t;
        y_ = Integrator::Dense(step, t);
        if (dyn_.HasMemory() && IsActive(mode_.contact)) dyn_.CommitStep(y_);
        const PlanarEvaluation before = dyn_.Evaluate(y_, mode_, t);
        // Events that fall on the same instant (within the location tolerance) switch together.
        for (int i = 0; i < kEventCount; ++i) {
          if (i == first || (e0.event[i] > 0.0 && before.event[i] <= 0.0)) {
            Transition(t, i, before);
          }
        }
        Resolve();
        if (stick_pending_ && mode_.contact == ContactMode::kStuck &&
            !traj_.key.reached_common_velocity) {
          traj_.key.reached_common_velocity = true;
          traj_.key.common_velocity_t_s = t;
          traj_.key.bullet_delta_v_common_mps = DeltaV(0);
          traj_.key.target_delta_v_common_mps = DeltaV(1);
        }
        if (stick_pending_ && mode_.contact == ContactMode::kStuck) KeepEpisodeDeltaV(kFirst);
        stick_pending_ = false;
        e0 = dyn_.Evaluate(y_, mode_, t);
        Track(t, e0);
        h = std::max(h, 1e-6);
      }
      TrackMotion(t);
      if (!sp.run_to_rest && traj_.key.separated && !IsActive(mode_.contact) &&
          t - traj_.key.separation_t_s >= sp.separation_hold_s) {
        traj_.key.end_reason = "vehicles stayed apart for the separation hold time";
        break;
      }
      if (!sp.run_to_rest && !IsActive(mode_.contact) && AtRest()) {
        traj_.key.end_reason = "both vehicles at rest";
        break;
      }
      if (sp.run_to_rest && rest_since_s_[0] && rest_since_s_[1]) {
        traj_.key.end_reason = IsActive(mode_.contact) ? "both vehicles at rest, still in contact"
                                                       : "both vehicles at rest";
        break;
      }
      if (options_.recording == core::Recording::kKeyInstants &&
          mode_.contact == ContactMode::kEnded) {
        // The corner has passed the end of the side: the contact cannot close again, so no key
        // instant can change, and a run that keeps nothing else is done.
        traj_.key.end_reason = "contact ended for good (only the key instants were kept)";
        break;
      }
    }
    traj_.key.peak_normal_force_N = peak_normal_N_;
    traj_.key.peak_overlap_m = peak_overlap_m_;
    for (int v = 0; v < 2; ++v) {
      traj_.key.rest[v].reset();
      if (!rest_since_s_[v]) continue;
      traj_.key.rest[v] =
          core::RestPose{y_[6 * v], y_[6 * v + 1], y_[6 * v + 2], *rest_since_s_[v]};
    }
    traj_.key.max_yaw_change_rad = max_yaw_change_rad_;
    traj_.key.end_normal_force_N =
        IsActive(mode_.contact) ? dyn_.Evaluate(y_, mode_, t_).normal_N : 0.0;
    if (const SmacContact* smac = dyn_.smac()) {
      traj_.target_crush = smac->TargetSideProfile();
      traj_.bullet_crush = smac->BulletCornerProfile();
    }
    if (IsActive(mode_.contact)) CloseEpisode(t_, false);
    for (int i = 0; i < kMaxSecondContacts; ++i) {
      if (mode_.second[i].active) CloseEpisode(t_, false, kSecond + i);
    }
    KeepEnergy();
  }

  /// The state where the run ended.
  const PlanarState& State() const { return y_; }

 private:
  void StartWithoutContact(const ImpactSetup& setup) {
    mode_.contact = ContactMode::kEnded;
    dyn_.LeaveStrikingCornerOut();
    free_run_ = true;
    traj_.key.separated = true;
    traj_.key.separation_t_s = 0.0;
    traj_.key.separation_reason = "impulse at t = 0";
    for (int v = 0; v < 2; ++v) {
      const PlanarBodyState& b = v == 0 ? setup.bullet : setup.target;
      const AxleModel& am = dyn_.axle_model(v);
      const double axle_v_mps[2] = {b.v_mps + am.a_m * b.r_radps, b.v_mps - am.b_m * b.r_radps};
      for (int a = 0; a < 2; ++a) {
        mode_.axle[v][a] = axle_v_mps[a] > 0.0   ? AxleMode::kSlipNegative
                           : axle_v_mps[a] < 0.0 ? AxleMode::kSlipPositive
                                                 : AxleMode::kGrip;
      }
    }
  }

  /// The driver inputs of vehicle v take over (start of their window): brakes on a car at rest
  /// hold it; on a moving one they brake (or, locked, slide) against its travel.
  void StartDriver(int v) {
    if (!dyn_.driver(v).BrakesOn()) return;
    const double u = y_[6 * v + 3];
    if (u == 0.0) {
      mode_.tire[v] = {TireMode::kHeld, TireMode::kHeld};
      return;
    }
    mode_.travel[v] = u > 0.0 ? 1 : -1;
    const TireMode moving = dyn_.driver(v).brakes_locked ? TireMode::kSliding : TireMode::kBraked;
    mode_.tire[v] = {moving, moving};
  }

  /// A held car's brakes give way: it moves against the holding force, braked (locked: sliding).
  void StartMoving(int v, const PlanarEvaluation& e) {
    const int pushed = e.vehicle[v].hold_force_N > 0.0 ? -1 : 1;
    const TireMode moving = dyn_.driver(v).brakes_locked ? TireMode::kSliding : TireMode::kBraked;
    mode_.tire[v] = {moving, moving};
    // The way it starts to roll must be the way its acceleration takes it: in a spin the
    // kinematic v*r of du/dt = a_x + v*r can outweigh the push the holding force saw. Without
    // that check the brakes could drive a car the wrong way (their force opposes `travel`).
    for (const int travel : {pushed, -pushed}) {
      mode_.travel[v] = travel;
      if (travel * dyn_.Evaluate(y_, mode_, t_).derivative[6 * v + 3] > 0.0) return;
    }
    mode_.travel[v] = pushed;
  }

  /// Braked <-> sliding on axle a of vehicle v; an axle that rolls again takes the lateral state
  /// its sideways velocity gives.
  void SwitchLock(int v, int a) {
    TireMode& tm = mode_.tire[v][a];
    if (tm == TireMode::kBraked) {
      tm = TireMode::kSliding;
    } else {
      tm = TireMode::kBraked;
      SetLateralFromVelocity(v, a);
    }
  }

  /// Lateral axle state from the sideways velocity: slipping against it, or gripping at zero
  /// (the consistency pass then checks the grip against the limit).
  void SetLateralFromVelocity(int v, int only_axle = -1) {
    const AxleModel& am = dyn_.axle_model(v);
    const double vl = y_[6 * v + 4], r = y_[6 * v + 5];
    const double axle_v_mps[2] = {vl + am.a_m * r, vl - am.b_m * r};
    for (int a = 0; a < 2; ++a) {
      if (only_axle >= 0 && a != only_axle) continue;
      mode_.axle[v][a] = axle_v_mps[a] > 0.0   ? AxleMode::kSlipNegative
                         : axle_v_mps[a] < 0.0 ? AxleMode::kSlipPositive
                                               : AxleMode::kGrip;
    }
  }

  /// Where the run must end [s]: end_time_s, or in a run to rest after separation, the rest time
  /// limit after it.
  double RunEnd_s() const {
    const core::SolverParams& sp = sc_.solver;
    if (sp.run_to_rest && traj_.key.separated && !IsActive(mode_.contact)) {
      return traj_.key.separation_t_s + sp.rest_time_limit_s;
    }
    return sp.end_time_s;
  }

  /// Both cars' delta-V at the first separation (the contact's, before any braking after it).
  void KeepSeparationDeltaV() {
    if (traj_.key.delta_v_at_separation_mps) return;
    traj_.key.delta_v_at_separation_mps = std::array<double, 2>{DeltaV(0), DeltaV(1)};
  }

  /// Distance of `v`'s corners from its CG [m] (its fastest point turns on this radius).
  double CornerRadius_m(int v) const {
    const core::VehicleParams& p = v == 0 ? sc_.bullet : sc_.target;
    return 0.5 * std::hypot(p.length_m, p.width_m);
  }

  /// Each vehicle's largest yaw change, and since when it has been at rest (run to rest: every
  /// point of it slower than kRunToRestSpeed_mps).
  void TrackMotion(double t) {
    if (free_run_) {
      // The impulse model's run-out: how deep the striking corner comes back into the struck car
      // (its contact ended at t = 0 by assumption; physics_checks.h).
      traj_.key.reentry_depth_m =
          std::max(traj_.key.reentry_depth_m, -dyn_.StrikingCornerClearance_m(y_));
    }
    for (int v = 0; v < 2; ++v) {
      max_yaw_change_rad_[v] = std::max(max_yaw_change_rad_[v], std::abs(y_[6 * v + 2] - psi0_[v]));
      const double speed_mps =
          std::hypot(y_[6 * v + 3], y_[6 * v + 4]) + std::abs(y_[6 * v + 5]) * CornerRadius_m(v);
      const double rest_mps = sc_.solver.run_to_rest ? kRunToRestSpeed_mps : kRestSpeed_mps;
      if (speed_mps > rest_mps) {
        rest_since_s_[v].reset();
      } else if (!rest_since_s_[v]) {
        rest_since_s_[v] = t;
      }
    }
  }

  bool AtRest() const {
    for (int v = 0; v < 2; ++v) {
      if (std::hypot(y_[6 * v + 3], y_[6 * v + 4]) > kRestSpeed_mps) return false;
    }
    return true;
  }

  void CheckFinite(double t, const PlanarState& y) const {
    static const char* kNames[6] = {"x",       "y", "heading", "forward speed u", "lateral speed v",
                                    "yaw rate"};
    for (int i = 0; i < kDynamicStateSize; ++i) {
      if (!std::isfinite(y[i])) {
        std::ostringstream msg;
        if (i < kRigidStateSize) {
          msg << "planar model: the " << kVehicleName[i / 6] << " " << kNames[i % 6];
        } else if (i >= kBodyStateSize) {
          msg << "planar model: the " << kVehicleName[(i - kBodyStateSize) / 2] << " "
              << kAxleName[(i - kBodyStateSize) % 2] << " tire deflection";
        } else {
          msg << "planar model: the " << kVehicleName[(i - kRigidStateSize) / 2]
              << (dyn_.effects().BodyRollOn() ? " body roll" : " body offset");
        }
        msg << " became non-finite near t = " << t << " s";
        throw core::ModelError(msg.str());
      }
    }
  }

  double EventValue(const Integrator::Step& step, int index, double t) const {
    return dyn_.Evaluate(Integrator::Dense(step, t), mode_, t).event[index];
  }

  /// The event's root on the step [t0, t1] with g(t0) > 0 >= g(t1) (illinois.h); returns a time
  /// where g <= 0.
  double LocateRoot(const Integrator::Step& step, int index, double g0, double g1) const {
    IllinoisBracket bracket{step.t0_s, g0, step.t0_s + step.h_s, g1};
    ShrinkIllinois([&](double t) { return EventValue(step, index, t); }, bracket,
                   kRootTimeTolerance_s, kMaxRootEvaluations);
    return bracket.b;
  }

  void AddEvent(double t, const std::string& what) { traj_.events.push_back({t, what}); }

  /// Applies the mode change that event `index` calls for at time t.
  void Transition(double t, int index, const PlanarEvaluation& e) {
    if (index < 4) {
      const int v = index / 2, a = index % 2;
      AxleMode& m = mode_.axle[v][a];
      if (m == AxleMode::kGrip) {
        const double force = a == 0 ? e.vehicle[v].front_force_N : e.vehicle[v].rear_force_N;
        m = force >= 0.0 ? AxleMode::kSlipPositive : AxleMode::kSlipNegative;
        AddEvent(t, std::string(kVehicleName[v]) + " " + kAxleName[a] + " axle slips");
      } else {
        m = AxleMode::kGrip;
        AddEvent(t, std::string(kVehicleName[v]) + " " + kAxleName[a] + " axle grips");
      }
      return;
    }
    if (index == kFriction) {
      if (mode_.contact == ContactMode::kStuck) {
        // Unloading to zero overlap at the moment of release opens the contact (docs/model.md).
        if (e.event[kActivation] <= 0.0) return;
        mode_.contact = StickSlipFriction::ReleaseDirection(e.tangent_N) > 0
                            ? ContactMode::kSlidePositive
                            : ContactMode::kSlideNegative;
        AddEvent(t, "contact releases into sliding");
      } else if (IsActive(mode_.contact)) {
        mode_.contact = ContactMode::kStuck;
        AddEvent(t, "contact sticks");
        stick_pending_ = true;
      }
      return;
    }
    if (index == kActivation) {
      if (IsActive(mode_.contact)) {
        mode_.contact = ContactMode::kOpen;
        traj_.key.separated = true;
        traj_.key.separation_t_s = t;
        traj_.key.separation_reason = "overlap closed";
        KeepSeparationDeltaV();
        // The crush contact's surfaces part and touch again while its crushed corner is still in
        // the crush: one episode, closed at the last parting.
        CloseEpisode(t, true, kFirst, /*provisional=*/dyn_.smac() != nullptr);
        AddEvent(t, "vehicles separate");
      } else if (mode_.contact == ContactMode::kOpen) {
        mode_.contact = e.kin.tangential_slip_mps >= 0.0 ? ContactMode::kSlidePositive
                                                         : ContactMode::kSlideNegative;
        traj_.key.separated = false;
        if (episode_[kFirst].index < 0) OpenEpisode(t, e.kin);
        AddEvent(t, "contact closes again");
      }
      return;
    }
    if (index == kBulletRoll || index == kTargetRoll) {
      const int v = index - kBulletRoll;
      RollMode& m = mode_.roll[v];
      if (m == RollMode::kRest) {
        m = RollDirection(e.vehicle[v].rolling_force_N);
        AddEvent(t, std::string(kVehicleName[v]) + " starts to roll");
      } else {
        m = RollMode::kRest;
        y_[6 * v + 3] = 0.0;
        AddEvent(t, std::string(kVehicleName[v]) + " comes to rest (rolling resistance holds it)");
      }
      return;
    }
    if (index >= kBulletFrontTire && index <= kTargetRearTire) {
      const int v = (index - kBulletFrontTire) / 2, a = (index - kBulletFrontTire) % 2;
      const bool locks = mode_.tire[v][a] == TireMode::kBraked;
      SwitchLock(v, a);
      AddEvent(t, std::string(kVehicleName[v]) + " " + kAxleName[a] +
                      (locks ? " wheels lock: the axle slides" : " wheels roll again, braked"));
      return;
    }
    if (index == kBulletStop || index == kTargetStop) {
      const int v = index - kBulletStop;
      if (mode_.tire[v][0] == TireMode::kHeld) {
        StartMoving(v, e);
        AddEvent(t, std::string(kVehicleName[v]) + " moves against its brakes");
      } else {
        for (int a = 0; a < 2; ++a) {
          if (mode_.tire[v][a] == TireMode::kSliding) SetLateralFromVelocity(v, a);
        }
        mode_.tire[v] = {TireMode::kHeld, TireMode::kHeld};
        y_[6 * v + 3] = 0.0;
        // u reaches zero also in a spin, with the car still sliding sideways: then only its
        // wheels stop turning (the brakes hold them; the car slides on).
        const bool sliding =
            std::hypot(y_[6 * v + 4], y_[6 * v + 5] * CornerRadius_m(v)) > kRunToRestSpeed_mps;
        AddEvent(t, std::string(kVehicleName[v]) +
                        (sliding ? " wheels stop turning (its brakes hold them; it slides on)"
                                 : " comes to rest (its brakes hold it)"));
      }
      return;
    }
    if (index == kBulletDriver || index == kTargetDriver) {
      const int v = index - kBulletDriver;
      if (++mode_.driver_phase[v] == 1) {
        StartDriver(v);
        AddEvent(t, std::string(kVehicleName[v]) + " driver inputs start");
      } else {
        for (int a = 0; a < 2; ++a) {
          if (mode_.tire[v][a] == TireMode::kSliding) SetLateralFromVelocity(v, a);
        }
        mode_.tire[v] = {TireMode::kRolling, TireMode::kRolling};
        AddEvent(t, std::string(kVehicleName[v]) + " driver inputs end");
      }
      return;
    }
    if (index == kOutlineTouch) {
      StartSecondContact(t);
      return;
    }
    if (index >= kSecondContactEnds && index < kSecondContactEnds + kMaxSecondContacts) {
      const int slot = index - kSecondContactEnds;
      if (!mode_.second[slot].active) return;
      const std::string what = traj_.contacts[episode_[kSecond + slot].index].corner;
      CloseEpisode(t, true, kSecond + slot);
      mode_.second[slot].active = false;
      AddEvent(t, "second contact ends (" + what + " corner)");
      return;
    }
    if (index == kOverlapPeak) {
      mode_.unloading = !mode_.unloading;
      AddEvent(t, mode_.unloading ? "overlap peaks: the contact unloads"
                                  : "overlap passes its deepest value: the contact loads again");
      return;
    }
    if (index == kSideEnds && mode_.contact != ContactMode::kEnded) {
      if (IsActive(mode_.contact) || !traj_.key.separated) {
        traj_.key.separated = true;
        traj_.key.separation_t_s = t;
        traj_.key.separation_reason = "corner passed the end of the side";
        KeepSeparationDeltaV();
      }
      if (IsActive(mode_.contact)) CloseEpisode(t, true);
      episode_[kFirst].index = -1;
      mode_.contact = ContactMode::kEnded;
      AddEvent(t, "corner passes the end of the target's side");
    }
  }

  /// Makes the mode consistent with the forces it implies (Table 1 limits, Coulomb stick limit).
  void Resolve() {
    for (int pass = 0; pass < kMaxModeIterations; ++pass) {
      const PlanarEvaluation e = dyn_.Evaluate(y_, mode_, t_);
      bool changed = false;
      for (int v = 0; v < 2; ++v) {
        const AxleModel& am = dyn_.axle_model(v);
        if (am.TiresOff() || dyn_.brush()) continue;  // the brush law has no grip or slip mode
        const double force[2] = {e.vehicle[v].front_force_N, e.vehicle[v].rear_force_N};
        const bool driven = dyn_.DriverOn(v);
        const double limit[2] = {driven ? e.vehicle[v].lateral_limit_N[0] : am.front_limit_N,
                                 driven ? e.vehicle[v].lateral_limit_N[1] : am.rear_limit_N};
        for (int a = 0; a < 2; ++a) {
          if (mode_.tire[v][a] == TireMode::kSliding) continue;
          if (mode_.axle[v][a] == AxleMode::kGrip && std::abs(force[a]) > limit[a]) {
            mode_.axle[v][a] = force[a] >= 0.0 ? AxleMode::kSlipPositive : AxleMode::kSlipNegative;
            changed = true;
          }
        }
      }
      for (int v = 0; v < 2; ++v) {
        if (mode_.roll[v] == RollMode::kRest && e.event[kBulletRoll + v] < 0.0) {
          mode_.roll[v] = RollDirection(e.vehicle[v].rolling_force_N);
          changed = true;
        }
      }
      for (int v = 0; v < 2; ++v) {
        if (!dyn_.DriverOn(v)) continue;
        if (mode_.tire[v][0] != TireMode::kHeld && mode_.tire[v][0] != TireMode::kRolling &&
            mode_.travel[v] * y_[6 * v + 3] < 0.0) {
          // Braked or sliding while rolling against its recorded travel: the brakes oppose the
          // way it rolls now.
          mode_.travel[v] = -mode_.travel[v];
          changed = true;
        }
        if (mode_.tire[v][0] == TireMode::kHeld && e.event[kBulletStop + v] < 0.0) {
          StartMoving(v, e);
          changed = true;
          continue;
        }
        for (int a = 0; a < 2; ++a) {
          const TireMode tm = mode_.tire[v][a];
          if ((tm == TireMode::kBraked || tm == TireMode::kSliding) &&
              e.event[kBulletFrontTire + 2 * v + a] < 0.0) {
            SwitchLock(v, a);
            changed = true;
          }
        }
      }
      if (mode_.contact == ContactMode::kStuck && e.event[kFriction] < 0.0) {
        mode_.contact = StickSlipFriction::ReleaseDirection(e.tangent_N) > 0
                            ? ContactMode::kSlidePositive
                            : ContactMode::kSlideNegative;
        changed = true;
      } else if (dyn_.smac() && IsActive(mode_.contact) && mode_.contact != ContactMode::kStuck &&
                 e.event[kFriction] < 0.0) {
        // Crush model: sliding slower than ZETAV is its "stuck" label (no stick constraint).
        mode_.contact = ContactMode::kStuck;
        changed = true;
      }
      if (!changed) return;
    }
  }

  /// The first pair's contact episode begins at t (docs/model.md "Contact episodes"): the pair's
  /// corner and side, the closing speed at the touch, and where the impulse and (crush model) the
  /// crush stand.
  void OpenEpisode(double t, const ContactKinematics& kin) {
    const ContactPairGeometry& g = dyn_.geometry();
    OpenEpisodeIn(kFirst, t, kin, std::string("bullet ") + CornerName(dyn_.striking_corner()),
                  std::string("target ") + (g.sigma > 0.0 ? "left" : "right"), 1, kImpulseIndex);
    if (const SmacContact* smac = dyn_.smac()) episode_crush_ = smac->TargetSideProfile();
  }

  /// A second contact's episode begins at t in `slot` (kSecond + i).
  void OpenSecondEpisode(int slot, double t, const SecondContact& second,
                         const ContactKinematics& kin) {
    const int owner = second.corner_vehicle, struck = 1 - owner;
    OpenEpisodeIn(
        slot, t, kin, std::string(kVehicleName[owner]) + " " + CornerName(second.corner),
        std::string(kVehicleName[struck]) + " " + (second.geometry.sigma > 0.0 ? "left" : "right"),
        struck, kSecondImpulseIndex + 2 * (slot - kSecond));
  }

  void OpenEpisodeIn(int slot, double t, const ContactKinematics& kin, const std::string& corner,
                     const std::string& side, int struck, int impulse_index) {
    EpisodeSlot& e = episode_[slot];
    e.index = static_cast<int>(traj_.contacts.size());
    core::ContactEpisode& ep = traj_.contacts.emplace_back();
    ep.start_s = ep.end_s = t;
    ep.corner = corner;
    ep.side = side;
    ep.struck_is_target = struck == 1;
    ep.closing_speed_mps = std::hypot(kin.tangential_slip_mps, kin.overlap_rate_mps);
    e.min_m = e.max_m = kin.p_x_m;
    e.struck = struck;
    e.impulse_index = impulse_index;
    e.impulse_Ns = {y_[impulse_index], y_[impulse_index + 1]};
    e.v0 = core::BodyToInertial(y_[6 * struck + 2], y_[6 * struck + 3], y_[6 * struck + 4]);
    e.delta_v_kept = false;
  }

  /// The open episode of `slot` ends at t: parted (`ended`) or cut by the end of the run.
  /// `provisional`: the values are written but the episode stays open (the crush contact's
  /// surfaces part and touch again while its crushed corner is still in the crush: one episode,
  /// whose values are those of its last parting).
  void CloseEpisode(double t, bool ended, int slot = kFirst, bool provisional = false) {
    EpisodeSlot& e = episode_[slot];
    if (e.index < 0) return;
    core::ContactEpisode& ep = traj_.contacts[e.index];
    ep.end_s = t;
    ep.ended = ended;
    ep.impulse_Ns = {y_[e.impulse_index] - e.impulse_Ns[0],
                     y_[e.impulse_index + 1] - e.impulse_Ns[1]};
    KeepEpisodeDeltaV(slot, provisional);
    const SmacContact* smac = dyn_.smac();
    if (smac && slot == kFirst) {
      ep.damage_length_m = core::CrushedExtent_m(smac->TargetSideProfile(), episode_crush_);
    } else {
      ep.damage_length_m = e.max_m - e.min_m + core::DamagePatchWidth_m(sc_);
    }
    if (!provisional) e.index = -1;
  }

  /// The struck car's delta-V in the open episode of `slot`, at its first common velocity or its
  /// end.
  void KeepEpisodeDeltaV(int slot = kFirst, bool provisional = false) {
    EpisodeSlot& e = episode_[slot];
    if (e.index < 0 || e.delta_v_kept) return;
    const int v = e.struck;
    const core::PlanarVector now =
        core::BodyToInertial(y_[6 * v + 2], y_[6 * v + 3], y_[6 * v + 4]);
    traj_.contacts[e.index].target_delta_v_mps = std::hypot(now.x - e.v0.x, now.y - e.v0.y);
    e.delta_v_kept = !provisional;
  }

  /// A corner other than the striking one has entered the other car's outline at t: a second
  /// contact, applied from here with the contact law (PlanarDynamics::StartSecondContact refuses,
  /// with core::ModelError, what it cannot apply).
  void StartSecondContact(double t) {
    const CornerTouch touch = dyn_.NearestTouch(y_, mode_);
    const SecondContact started = dyn_.StartSecondContact(touch, y_, mode_, t);
    int slot = 0;
    while (mode_.second[slot].active) ++slot;  // StartSecondContact found one free
    mode_.second[slot] = started;
    OpenSecondEpisode(kSecond + slot, t, started, dyn_.SecondKinematics(y_, started));
    AddEvent(t, "second contact: the " + traj_.contacts.back().corner + " corner on the " +
                    traj_.contacts.back().side + " side");
  }

  /// Both cars' kinetic energy at `y` [J].
  double KineticEnergy_J(const PlanarState& y) const {
    double energy_J = 0.0;
    for (int v = 0; v < 2; ++v) {
      const core::VehicleParams& p = v == 0 ? sc_.bullet : sc_.target;
      const int o = 6 * v;
      energy_J += 0.5 * p.mass_kg * (y[o + 3] * y[o + 3] + y[o + 4] * y[o + 4]) +
                  0.5 * p.yaw_inertia_kgm2 * y[o + 5] * y[o + 5];
    }
    return energy_J;
  }

  /// The energy budget of the run (docs/model.md "The energy budget").
  void KeepEnergy() {
    core::EnergyBudget b;
    b.kinetic_before_J = KineticEnergy_J(y_start_);
    b.kinetic_after_J = KineticEnergy_J(y_);
    double contact_stored_J = 0.0;
    if (IsActive(mode_.contact) && !dyn_.smac()) {
      const PlanarEvaluation e = dyn_.Evaluate(y_, mode_, t_);
      contact_stored_J = dyn_.contact_law().StoredEnergy_J(e.kin.overlap_m, e.normal_N);
    }
    const double treads_J = dyn_.TireEnergy_J(y_) - dyn_.TireEnergy_J(y_start_);
    b.contact_J = y_[kContactWorkIndex] - contact_stored_J;
    b.tires_J = y_[kTireWorkIndex] - treads_J;
    b.other_J = y_[kOtherWorkIndex];
    b.stored_J = contact_stored_J + treads_J;
    traj_.energy = b;
  }

  double DeltaV(int v) const {
    const core::PlanarVector now =
        core::BodyToInertial(y_[6 * v + 2], y_[6 * v + 3], y_[6 * v + 4]);
    return std::hypot(now.x - v0_[v].x, now.y - v0_[v].y);
  }

  void Track(double, const PlanarEvaluation& e) {
    for (int i = 0; i < kMaxSecondContacts; ++i) {
      EpisodeSlot& second = episode_[kSecond + i];
      if (!mode_.second[i].active || second.index < 0) continue;
      second.min_m = std::min(second.min_m, e.second_kin[i].p_x_m);
      second.max_m = std::max(second.max_m, e.second_kin[i].p_x_m);
    }
    if (!IsActive(mode_.contact)) return;
    EpisodeSlot& first = episode_[kFirst];
    first.min_m = std::min(first.min_m, e.contact_position_m);
    first.max_m = std::max(first.max_m, e.contact_position_m);
    traj_.key.min_position_m = std::min(traj_.key.min_position_m, e.contact_position_m);
    traj_.key.max_position_m = std::max(traj_.key.max_position_m, e.contact_position_m);
    peak_normal_N_ = std::max(peak_normal_N_, e.normal_N);
    peak_overlap_m_ = std::max(peak_overlap_m_, e.contact_overlap_m);
  }

  /// Records the samples whose times fall in (step start, t_until].
  void EmitSamples(const Integrator::Step& step, double t_until) {
    if (options_.recording == core::Recording::kKeyInstants) return;
    const double dt = 1.0 / sc_.solver.output_hz;
    while (true) {
      const double ts = next_sample_ * dt;
      if (ts > t_until + 1e-12) return;
      if (options_.record_forces) {
        const PlanarState y = Integrator::Dense(step, ts);
        const PlanarEvaluation e = dyn_.Evaluate(y, mode_, ts);
        Record(ts, y, e.derivative, &e);
      } else {
        PlanarState y, dydt;
        Integrator::DenseWithDerivative(step, ts, y, dydt);
        Record(ts, y, dydt, nullptr);
      }
      ++next_sample_;
    }
  }

  /// Records one sample from the state and its derivative; forces come from `e` when given.
  void Record(double t, const PlanarState& y, const PlanarState& dydt, const PlanarEvaluation* e) {
    if (options_.recording == core::Recording::kKeyInstants) return;
    // Without stored samples each one is built here (every run sets the same fields of it) and
    // reduced for the summary.
    const bool keep = options_.recording == core::Recording::kSamples;
    core::Sample& s = keep ? traj_.samples.emplace_back() : sample_;
    s.t_s = t;
    for (int v = 0; v < 2; ++v) {
      core::VehicleSample& vs = v == 0 ? s.bullet : s.target;
      const int o = 6 * v;
      vs.x_m = y[o];
      vs.y_m = y[o + 1];
      vs.psi_rad = y[o + 2];
      vs.u_mps = y[o + 3];
      vs.v_mps = y[o + 4];
      vs.r_radps = y[o + 5];
      if (dyn_.effects().BodyRollOn()) {
        // Accelerometer at the CG, h*sin(phi) along body y from the roll axis (body_roll.h).
        const double h_m = dyn_.roll_model(v).Arm_m();
        const double phi = y[kRigidStateSize + 2 * v], phi_rate = y[kRigidStateSize + 2 * v + 1];
        const double phi_acc = dydt[kRigidStateSize + 2 * v + 1];
        const double e_m = h_m * std::sin(phi), e_rate = h_m * std::cos(phi) * phi_rate;
        const double e_acc = h_m * (std::cos(phi) * phi_acc - std::sin(phi) * phi_rate * phi_rate);
        vs.ax_mps2 = dydt[o + 3] - dydt[o + 5] * e_m - vs.r_radps * e_rate -
                     (vs.v_mps + e_rate) * vs.r_radps;
        vs.ay_mps2 = dydt[o + 4] + e_acc + (vs.u_mps - vs.r_radps * e_m) * vs.r_radps;
        vs.roll_rad = phi;
      } else if (dyn_.effects().SprungOn()) {
        // Accelerometer on the body (sprung_mass.h): velocity (u - r*e, v + de/dt).
        const double e_m = y[kRigidStateSize + 2 * v], e_rate = y[kRigidStateSize + 2 * v + 1];
        vs.ax_mps2 = dydt[o + 3] - dydt[o + 5] * e_m - vs.r_radps * e_rate -
                     (vs.v_mps + e_rate) * vs.r_radps;
        vs.ay_mps2 = dydt[o + 4] + dydt[kRigidStateSize + 2 * v + 1] +
                     (vs.u_mps - vs.r_radps * e_m) * vs.r_radps;
      } else {
        vs.ax_mps2 = dydt[o + 3] - vs.v_mps * vs.r_radps;
        vs.ay_mps2 = dydt[o + 4] + vs.u_mps * vs.r_radps;
      }
      vs.yaw_accel_radps2 = dydt[o + 5];
      vs.front_tire_deflection_m = y[DeflectionIndex(v, 0)];
      vs.rear_tire_deflection_m = y[DeflectionIndex(v, 1)];
      // A locked (sliding) axle slips in every direction.
      vs.front_axle = mode_.tire[v][0] == TireMode::kSliding ? core::AxleState::kSlip
                                                             : ToAxleState(mode_.axle[v][0]);
      vs.rear_axle = mode_.tire[v][1] == TireMode::kSliding ? core::AxleState::kSlip
                                                            : ToAxleState(mode_.axle[v][1]);
      if (e) {
        vs.front_axle_force_N = e->vehicle[v].front_force_N;
        vs.rear_axle_force_N = e->vehicle[v].rear_force_N;
        vs.front_axle_fx_N = e->vehicle[v].axle_fx_N[0];
        vs.rear_axle_fx_N = e->vehicle[v].axle_fx_N[1];
      }
    }
    s.contact.state = ToContactState(mode_.contact);
    if (e) {
      s.contact.overlap_m = e->contact_overlap_m;
      s.contact.normal_force_N = e->normal_N;
      s.contact.tangent_force_N = e->tangent_N;
      s.contact.position_m = e->contact_position_m;
    }
    if (const SmacContact* smac = dyn_.smac()) s.contact.max_crush_m = smac->MaxTargetCrush_m();
    if (dyn_.effects().BodyRollOn()) {
      const ContactHeight h = e ? e->height : dyn_.Frames(y).height;
      s.contact.height_m = h.height_m;
      s.contact.trace_drop_m = h.TraceDrop_m();
    }
    if (!keep) traj_.reduction.Add(s);
  }

  const core::Scenario& sc_;
  PlanarOptions options_;
  PlanarDynamics dyn_;
  PlanarState y_;
  PlanarMode mode_;
  core::PlanarVector v0_[2];  // starting inertial velocities [m/s]
  core::Trajectory& traj_;
  core::Sample sample_;  // the sample being reduced (Recording::kSummary)
  long next_sample_ = 0;
  double t_ = 0.0;              // time of y_
  bool stick_pending_ = false;  // a slide-to-stick event waits for the consistency pass
  bool free_run_ = false;       // started apart (the impulse model's run-out)
  double peak_normal_N_ = 0.0;
  double peak_overlap_m_ = 0.0;
  double psi0_[2] = {0.0, 0.0};  // headings at t = 0 [rad]
  PlanarState y_start_;          // the state at t = 0
  /// An open contact episode: where it is in traj_.contacts (-1: none open), its contact
  /// positions, the impulse and the struck car's velocity at its start.
  struct EpisodeSlot {
    int index = -1;
    double min_m = 0.0, max_m = 0.0;
    int struck = 1;
    int impulse_index = kImpulseIndex;
    std::array<double, 2> impulse_Ns{0.0, 0.0};
    core::PlanarVector v0;
    bool delta_v_kept = false;
  };
  static constexpr int kFirst = 0, kSecond = 1;
  std::array<EpisodeSlot, 1 + kMaxSecondContacts> episode_;  // the first pair's, the second ones'
  std::vector<core::CrushPoint> episode_crush_;  // crush model: the crush at the first's start
  std::array<double, 2> max_yaw_change_rad_{0.0, 0.0};  // TrackMotion
  std::array<std::optional<double>, 2> rest_since_s_;   // TrackMotion: at rest since [s]
};

}  // namespace

void SimulatePlanarInto(const core::Scenario& scenario, const PlanarOptions& options,
                        core::Trajectory& out) {
  SimulatePlanarFromInto(scenario, PlaceVehicles(scenario), options, out);
}

void SimulatePlanarFromInto(const core::Scenario& scenario, const ImpactSetup& start,
                            const PlanarOptions& options, core::Trajectory& out) {
  PlanarRun run(scenario, start, options, out);
  run.Run();
}

void SimulatePlanarFreeInto(const core::Scenario& scenario, const ImpactSetup& start,
                            const PlanarOptions& options, core::Trajectory& out,
                            PlanarState* final_state) {
  PlanarRun run(scenario, start, options, out, /*in_contact=*/false);
  run.Run();
  if (final_state != nullptr) *final_state = run.State();
}

core::Trajectory SimulatePlanar(const core::Scenario& scenario, const PlanarOptions& options) {
  core::Trajectory out;
  SimulatePlanarInto(scenario, options, out);
  return out;
}

}  // namespace sideswipe::analytic
