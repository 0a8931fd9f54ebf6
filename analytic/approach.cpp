// The approach: each car's starting speed by the Illinois root finder, one joint run of both cars
// from their starts (contact not closed), its paths rotated and moved onto the stated poses (see
// approach.h).
#include "analytic/approach.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "analytic/illinois.h"
#include "analytic/outline_contact.h"
#include "analytic/planar_dynamics.h"
#include "analytic/planar_model.h"
#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/general_number.h"
#include "core/units.h"

namespace sideswipe::analytic {
namespace {

const char* kVehicleName[2] = {"bullet", "target"};

/// A number for a message, six significant digits.
std::string Shown(double value) {
  std::string out;
  core::AppendGeneralNumber(out, value, 6);
  return out;
}

/// An end-speed residual this small is a hit [m/s]: a thousandth of a km/h is far below what any
/// speed evidence resolves, and above the run's own integration error (rel_tolerance 1e-7 of a
/// road speed is 2e-6 m/s).
constexpr double kSpeedTolerance_mps = 1e-5;
/// The worst residual still reported as the approach (a root finder that ran out of evaluations on
/// a residual with round-off steps) [m/s]; beyond it the run fails.
constexpr double kSpeedFailure_mps = 1e-3;
constexpr int kMaxBracketSteps = 40;     // doublings of the bracket's step
constexpr int kMaxRootEvaluations = 60;  // Illinois budget
/// Overlap of the two outlines that the approach tolerates [m]: the outlines are rectangles while
/// the striking corner may sit inside the bullet's rectangle by its offset, and the last samples
/// before t = 0 are within an integration error of touching.
constexpr double kOverlapTolerance_m = 0.01;

/// The run's length before first contact [s]: solver.start_before_contact_s rounded up to whole
/// output intervals, so the approach's samples fall on the contact run's time grid.
double ApproachLength_s(const core::SolverParams& sp) {
  return std::ceil(sp.start_before_contact_s * sp.output_hz - 1e-9) / sp.output_hz;
}

/// Driver inputs on a clock that starts at the start of the run (t + T).
core::DriverInputs Shifted(core::DriverInputs d, double shift_s) {
  d.start_s += shift_s;
  d.end_s += shift_s;
  for (auto* table : {&d.brake_table_s_mps2, &d.drive_table_s_N, &d.steer_table_s_rad}) {
    for (auto& row : *table) row.first += shift_s;
  }
  return d;
}

/// The scene of the approach run: its clock starts at -T, it lasts T, and only its end time ends
/// it (a run to rest keeps the coasting cars' rolling resistance of the contact run).
core::Scenario ApproachScenario(const core::Scenario& s, double length_s) {
  core::Scenario a = s;
  a.bullet_driver = Shifted(s.bullet_driver, length_s);
  a.target_driver = Shifted(s.target_driver, length_s);
  a.solver.start_before_contact_s = 0.0;
  a.solver.end_time_s = length_s;
  a.solver.rest_time_limit_s = length_s;
  a.solver.separation_hold_s = 2.0 * length_s + 1.0;
  return a;
}

bool SteersBeforeContact(const core::DriverInputs& d, double first_s) {
  if (!d.SteerOn()) return false;
  // The angle is piecewise linear in time: zero at every row time in [first_s, 0] and at both ends
  // means zero throughout.
  if (d.Steer_rad(first_s) != 0.0 || d.Steer_rad(0.0) != 0.0) return true;
  for (const auto& [t_s, angle_rad] : d.steer_table_s_rad) {
    if (t_s > first_s && t_s < 0.0 && angle_rad != 0.0) return true;
  }
  return false;
}

/// One run of both cars from `starting` speeds at the origin, heading 0; returns the final state.
/// `samples`: keep the time history (the final run), with the forces when `forces`; the root
/// finder's runs keep only the reduction, several times cheaper.
PlanarState RunFromOrigin(const core::Scenario& a, const ImpactSetup& placed,
                          const std::array<double, 2>& u0_mps, core::Trajectory& traj, bool samples,
                          bool forces = false) {
  ImpactSetup start;
  start.geometry = placed.geometry;
  start.bullet = PlanarBodyState{0.0, 0.0, 0.0, u0_mps[0], 0.0, 0.0};
  start.target = PlanarBodyState{0.0, 0.0, 0.0, u0_mps[1], 0.0, 0.0};
  PlanarOptions options;
  options.refuse_second_contacts = false;  // the cars start at the origin, one over the other
  options.record_forces = samples && forces;
  options.recording = samples ? core::Recording::kSamples : core::Recording::kSummary;
  PlanarState end;
  SimulatePlanarFreeInto(a, start, options, traj, &end);
  return end;
}

/// Vehicle v's speed at the start of the run that brings it to `u_contact_mps` at t = 0, the other
/// car parked (the two do not touch before the contact, so each is found alone).
double StartSpeed_mps(const core::Scenario& a, const ImpactSetup& placed, int v,
                      double u_contact_mps) {
  core::Scenario solo = a;
  (v == 0 ? solo.target_driver : solo.bullet_driver) = core::DriverInputs{};
  const double travel = u_contact_mps < 0.0 ? -1.0 : 1.0;  // a reversing bullet: u < 0
  const double wanted_mps = std::abs(u_contact_mps);
  core::Trajectory traj;
  // Residual of a starting speed w along the travel: the end speed along it minus the stated one.
  auto residual = [&](double w_mps) {
    std::array<double, 2> u0{0.0, 0.0};
    u0[v] = travel * w_mps;
    return travel * RunFromOrigin(solo, placed, u0, traj, /*samples=*/false)[6 * v + 3] -
           wanted_mps;
  };
  double w1 = wanted_mps, g1 = residual(w1);
  if (std::abs(g1) <= kSpeedTolerance_mps) return travel * w1;
  // Bracket: the end speed grows with the starting speed; step away from the residual's sign.
  double step = std::max(std::abs(g1), 0.01 * wanted_mps + 0.01);
  double w2 = w1, g2 = g1;
  for (int i = 0; i < kMaxBracketSteps; ++i) {
    w2 = g1 < 0.0 ? w1 + step : std::max(0.0, w1 - step);
    g2 = residual(w2);
    if (std::abs(g2) <= kSpeedTolerance_mps) return travel * w2;
    if ((g2 > 0.0) != (g1 > 0.0)) break;
    if (g1 > 0.0 && w2 == 0.0) {
      throw core::InputError(
          a.source_file + ": " + kVehicleName[v] + ".driver",
          "inputs before first contact that bring the " + std::string(kVehicleName[v]) +
              " above its stated speed from standstill",
          "an approach that reaches the stated speed of " +
              Shown(wanted_mps / core::units::kKph_mps) +
              " km/h at first contact (lower the drive force before t = 0, or shorten "
              "solver.start_before_contact_s)");
    }
    w1 = w2;
    g1 = g2;
    step *= 2.0;
  }
  if ((g2 > 0.0) == (g1 > 0.0)) {
    throw core::ModelError(std::string("approach: no starting speed of the ") + kVehicleName[v] +
                           " reaches its stated speed at first contact (last tried " +
                           Shown(w2 / core::units::kKph_mps) + " km/h, end speed off by " +
                           Shown(g2 / core::units::kKph_mps) + " km/h)");
  }
  IllinoisBracket bracket{std::min(w1, w2), w1 < w2 ? g1 : g2, std::max(w1, w2), w1 < w2 ? g2 : g1};
  std::optional<double> found;
  ShrinkIllinois(residual, bracket, 1e-12 * (1.0 + wanted_mps), kMaxRootEvaluations,
                 [&](double w, double g) {
                   if (std::abs(g) > kSpeedTolerance_mps) return false;
                   found = w;
                   return true;
                 });
  if (found) return travel * *found;
  const bool a_better = std::abs(bracket.fa) <= std::abs(bracket.fb);
  const double best = a_better ? bracket.fa : bracket.fb;
  if (!(std::abs(best) <= kSpeedFailure_mps)) {
    throw core::ModelError(std::string("approach: the ") + kVehicleName[v] +
                           "'s starting speed was not found (end speed still off by " +
                           Shown(best) + " m/s)");
  }
  return travel * (a_better ? bracket.a : bracket.b);
}

/// Corners of a vehicle's rectangle at a sample, inertial [m].
std::array<core::PlanarVector, 4> Outline(const core::VehicleParams& p,
                                          const core::VehicleSample& s) {
  return InertialOutline(VehicleOutline::Of(p), s.x_m, s.y_m, s.psi_rad);
}

/// The cars must not pass through each other before they first touch.
void RequireApart(const core::Scenario& s, const std::vector<core::Sample>& samples) {
  const double tolerance_m = kOverlapTolerance_m + std::max(std::abs(s.bullet_corner_offset_m[0]),
                                                            std::abs(s.bullet_corner_offset_m[1]));
  for (const core::Sample& x : samples) {
    const double depth_m = Penetration_m(Outline(s.bullet, x.bullet), Outline(s.target, x.target));
    if (depth_m <= tolerance_m) continue;
    throw core::InputError(
        s.source_file + ": solver.start_before_contact_s",
        Shown(s.solver.start_before_contact_s) + " s",
        "an approach on which the cars stay apart until first contact; at t = " + Shown(x.t_s) +
            " s the outlines overlap by " + Shown(depth_m) +
            " m: the driver inputs before contact (steer_deg, steer_deg_table, brakes) lead one "
            "car through the other, so the stated contact cannot be reached that way");
  }
}

/// First contact: the stated placement and forward speed of car v, with the lateral velocity, yaw
/// rate and compliance states its approach run `end` arrives with.
void HandOver(const PlanarState& end, int v, ImpactSetup& start) {
  PlanarBodyState& car = v == 0 ? start.bullet : start.target;
  car.v_mps = end[6 * v + 4];
  car.r_radps = end[6 * v + 5];
  // planar_dynamics.h: each car's offset or roll and its rate, then each car's two deflections.
  const int body = kRigidStateSize + 2 * v;
  start.compliance_state[body - kRigidStateSize] = end[body];
  start.compliance_state[body + 1 - kRigidStateSize] = end[body + 1];
  for (int axle = 0; axle < 2; ++axle) {
    const int i = DeflectionIndex(v, axle);
    start.compliance_state[i - kRigidStateSize] = end[i];
  }
}

}  // namespace

bool CarActsBeforeContact(const core::Scenario& scenario, int v) {
  const double first_s = -scenario.solver.start_before_contact_s;
  if (first_s >= 0.0) return false;
  const double speed_mps =
      v == 0 ? scenario.impact.approach_speed_mps : scenario.impact.target_speed_mps;
  const core::DriverInputs& d = scenario.Driver(v);
  return SteersBeforeContact(d, first_s) || (d.Any() && d.start_s < 0.0 && d.end_s > first_s) ||
         (d.brakes_locked && speed_mps != 0.0);
}

bool InputsBeforeContact(const core::Scenario& scenario) {
  return CarActsBeforeContact(scenario, 0) || CarActsBeforeContact(scenario, 1);
}

Approach ApproachToContact(const core::Scenario& scenario, bool want_samples) {
  Approach out;
  out.start = PlaceVehicles(scenario);
  if (!(scenario.solver.start_before_contact_s > 0.0)) return out;
  const double length_s = ApproachLength_s(scenario.solver);
  out.start_s = -length_s;
  if (!want_samples && !InputsBeforeContact(scenario)) return out;

  const core::Scenario a = ApproachScenario(scenario, length_s);
  const PlanarBodyState* stated[2] = {&out.start.bullet, &out.start.target};
  std::array<double, 2> u0_mps{};
  for (int v = 0; v < 2; ++v) u0_mps[v] = StartSpeed_mps(a, out.start, v, stated[v]->u_mps);

  core::Trajectory run;
  // Poses for the overlap check always; the forces only for a time history that is kept.
  const PlanarState end =
      RunFromOrigin(a, out.start, u0_mps, run, /*samples=*/true, /*forces=*/want_samples);
  // Each car's start pose: its path from the origin rotated and moved so that it ends on the
  // stated pose.
  std::array<double, 2> psi0_rad{};
  std::array<core::PlanarVector, 2> p0_m{};
  for (int v = 0; v < 2; ++v) {
    psi0_rad[v] = stated[v]->psi_rad - end[6 * v + 2];
    const core::PlanarVector r = core::BodyToInertial(psi0_rad[v], end[6 * v], end[6 * v + 1]);
    p0_m[v] = {stated[v]->x_m - r.x, stated[v]->y_m - r.y};
  }
  const long n = std::lround(length_s * scenario.solver.output_hz);
  for (core::Sample s : run.samples) {
    if (std::lround(s.t_s * scenario.solver.output_hz) >= n) break;
    s.t_s -= length_s;
    core::VehicleSample* cars[2] = {&s.bullet, &s.target};
    for (int v = 0; v < 2; ++v) {
      const core::PlanarVector r = core::BodyToInertial(psi0_rad[v], cars[v]->x_m, cars[v]->y_m);
      cars[v]->x_m = p0_m[v].x + r.x;
      cars[v]->y_m = p0_m[v].y + r.y;
      cars[v]->psi_rad += psi0_rad[v];
    }
    s.contact = core::ContactSample{};
    out.samples.push_back(s);
  }
  RequireApart(scenario, out.samples);
  for (core::Event e : run.events) {
    e.t_s -= length_s;
    if (e.t_s < 0.0) out.events.push_back(std::move(e));
  }
  for (int v = 0; v < 2; ++v) HandOver(end, v, out.start);
  if (!want_samples) {
    out.samples.clear();
    out.events.clear();
  }
  return out;
}

}  // namespace sideswipe::analytic
