// The scene-format key table (see scene_schema.h). Value status (paper/spec/estimate) lives in the
// data files; this table holds only names, units, types and ranges.
#include "core/scene_schema.h"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace sideswipe::core {
namespace {

using units::QuantityKind;
using QK = QuantityKind;
using VT = ValueType;

constexpr double kPi = std::numbers::pi;
constexpr double kKph = units::kKph_mps;

// Bounds per quantity kind [SI] (docs/input-bounds.md): a key takes its kind's bounds unless its
// row narrows them for what the key means. They catch absurd values (a typo's 1e308, an overflow in
// the unit conversion, a unit mistaken by orders of magnitude), not the validity of a model.
constexpr double kMaxSpeed_mps = 250.0 * kKph;  // a road vehicle's top speed
constexpr double kMaxTime_s = 600.0;            // the longest run (solver.end_time_s)
constexpr double kMaxApproach_s = 60.0;         // a minute of driving before the contact
constexpr double kMinStep_s = 1e-7;             // no contact or tire needs a finer step
constexpr double kMaxStep_s = 1.0;              // fixed steps of the 3-D scene and the crush model
constexpr double kMinStiffness_N_per_m = 1e2;   // 0.57 lbf/in: softer than any car body
constexpr double kMaxStiffness_N_per_m = 1e7;   // 57,000 lbf/in: a rigid barrier
constexpr double kMinKv_N_per_m2 = 1e2;         // crush stiffness Kv: softer than any structure
constexpr double kMaxQuadratic_N_per_m2 = 1e9;  // 1e7 N (kMaxForce_N) at 0.1 m of crush
constexpr double kMaxDamping_N_s_per_m = 1e6;   // critical damping of 1e7 N/m on 40 t: 1.3e6
constexpr double kMinInertia_kgm2 = 1.0;        // far below a quadricycle's roll inertia
constexpr double kMaxInertia_kgm2 = 1e7;        // a 40 t, 20 m truck's yaw inertia is 1.3e6
constexpr double kMaxForce_N = 1e7;             // 40 t decelerating at 25 g
constexpr double kMaxAcceleration_mps2 = 100.0 * units::kG_mps2;  // a severe crash pulse
constexpr double kMinFrequency_hz = 0.01;  // a 100 s period: no spring of a car
constexpr double kMaxFrequency_hz = 1e4;   // beyond any vehicle structure or sensor
constexpr double kMinTolerance = 1e-15;    // the round-off of a double
constexpr double kMaxTolerance = 1e-2;     // a 1 % error: coarser resolves no contact
constexpr double kMaxLength_m = 20.0;      // the longest vehicle (vehicle length_m)
constexpr double kMaxWidth_m = 2.6;        // the widest vehicle (vehicle width_m)

// clang-format off
const KeySpec kSchema[] = {
  // Top level.
  {.section = "", .base = "id", .type = VT::kString, .required = true,
   .doc = "short test name: letters, digits, - _ . (core/scene_id.h)"},
  {.section = "", .base = "title", .type = VT::kString, .doc = "free text"},

  // Vehicle files, and per-test overrides in [bullet] / [target].
  {.section = "vehicle", .base = "name", .type = VT::kString, .required = true},
  {.section = "vehicle", .base = "mass", .kind = QK::kMass, .required = true,
   .range = Range::kClosed, .lo = 100.0, .hi = 40000.0},
  {.section = "vehicle", .base = "yaw_inertia", .kind = QK::kInertia, .required = true,
   .range = Range::kClosed, .lo = kMinInertia_kgm2, .hi = kMaxInertia_kgm2},
  {.section = "vehicle", .base = "length", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 1.5, .hi = kMaxLength_m},
  {.section = "vehicle", .base = "width", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 1.0, .hi = kMaxWidth_m},
  {.section = "vehicle", .base = "height", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 0.8, .hi = 4.5},
  {.section = "vehicle", .base = "wheelbase", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 0.8, .hi = 12.0},
  {.section = "vehicle", .base = "cg_to_front_axle", .kind = QK::kLength, .required = true,
   .range = Range::kLowerOpen, .lo = 0.0, .hi = 12.0, .group = "cg_position",
   .doc = "inside the longest wheelbase (and this vehicle's, checked by the loader)"},
  {.section = "vehicle", .base = "front_weight_fraction", .required = true, .range = Range::kOpen,
   .lo = 0.0, .hi = 1.0, .group = "cg_position", .doc = "a = wheelbase * (1 - fraction)"},
  {.section = "vehicle", .base = "front_overhang", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxLength_m},
  {.section = "vehicle", .base = "track_front", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 0.8, .hi = kMaxWidth_m},
  {.section = "vehicle", .base = "track_rear", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 0.8, .hi = kMaxWidth_m},
  {.section = "vehicle", .base = "cg_height", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = 0.1, .hi = 2.5},
  {.section = "vehicle", .base = "roll_inertia", .kind = QK::kInertia, .required = true,
   .range = Range::kClosed, .lo = kMinInertia_kgm2, .hi = kMaxInertia_kgm2},
  {.section = "vehicle", .base = "pitch_inertia", .kind = QK::kInertia, .required = true,
   .range = Range::kClosed, .lo = kMinInertia_kgm2, .hi = kMaxInertia_kgm2},
  // Vehicle keys of the 3-D scene only (optional; defaults in vehicle.h).
  {.section = "vehicle", .base = "body_height", .kind = QK::kLength, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = 4.5, .doc = "height of the 3-D chassis box"},
  {.section = "vehicle", .base = "ground_clearance", .kind = QK::kLength,
   .range = Range::kClosed, .lo = 0.0, .hi = 2.0,
   .doc = "bottom of the 3-D chassis box above ground"},
  {.section = "vehicle", .base = "wheel_radius", .kind = QK::kLength, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = 1.5, .doc = "loaded tire radius of the 3-D wheels"},

  // [bullet] and [target].
  {.section = "bullet", .base = "vehicle", .type = VT::kString, .required = true,
   .doc = "vehicle file, relative to the scene file"},
  {.section = "bullet", .base = "corner_offset", .kind = QK::kLength, .type = VT::kNumberArray,
   .range = Range::kClosed, .lo = -kMaxWidth_m, .hi = kMaxWidth_m, .array_size = 2,
   .doc = "striking-corner offset (outward, outboard)"},
  {.section = "target", .base = "vehicle", .type = VT::kString, .required = true,
   .doc = "vehicle file, relative to the scene file"},

  // [impact].
  {.section = "impact", .base = "struck_side", .type = VT::kString, .required = true,
   .choices = "left|right"},
  {.section = "impact", .base = "bullet_corner", .type = VT::kString, .choices = "front|rear"},
  {.section = "impact", .base = "contact_point_x", .kind = QK::kLength, .required = true,
   .range = Range::kClosed, .lo = -0.5 * kMaxLength_m, .hi = 0.5 * kMaxLength_m,
   .doc = "target-frame x of the initial contact point (CG = 0, forward +)"},
  {.section = "impact", .base = "approach_angle", .kind = QK::kAngle, .required = true,
   .range = Range::kOpen, .lo = 0.0, .hi = kPi},
  // Each car's speed within a road vehicle's (250 km/h); the closing speed between them is
  // bounded by the loader (docs/input-bounds.md).
  {.section = "impact", .base = "approach_speed", .kind = QK::kSpeed, .required = true,
   .range = Range::kOpen, .lo = 0.0, .hi = kMaxSpeed_mps},
  {.section = "impact", .base = "target_speed", .kind = QK::kSpeed, .range = Range::kClosed,
   .lo = -kMaxSpeed_mps, .hi = kMaxSpeed_mps},

  // [contact].
  {.section = "contact", .base = "law", .type = VT::kString,
   .choices = "linear|quadratic|spring_dashpot|tabulated"},
  {.section = "contact", .base = "stiffness", .kind = QK::kStiffness, .range = Range::kClosed,
   .lo = kMinStiffness_N_per_m, .hi = kMaxStiffness_N_per_m},
  {.section = "contact", .base = "quadratic", .kind = QK::kQuadraticStiffness,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxQuadratic_N_per_m2},
  {.section = "contact", .base = "damping", .kind = QK::kDamping, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxDamping_N_s_per_m},
  {.section = "contact", .base = "table_deflection", .kind = QK::kLength,
   .type = VT::kNumberArray, .range = Range::kClosed, .lo = 0.0, .hi = kMaxWidth_m,
   .doc = "no crush deeper than the widest vehicle"},
  {.section = "contact", .base = "table_force", .kind = QK::kForce, .type = VT::kNumberArray,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxForce_N},
  {.section = "contact", .base = "mu_slide", .range = Range::kClosed, .lo = 0.0, .hi = 2.0},

  // [tires].
  {.section = "tires", .base = "mu", .range = Range::kClosed, .lo = 0.0, .hi = 2.0},
  {.section = "tires", .base = "model", .type = VT::kString, .choices = "coulomb|brush",
   .doc = "coulomb: the paper's grip or slip; brush: slip angles (docs/tires.md)"},
  // Brush tires (analytic/brush_tire.h): passenger-car tires lie near 8-12 per rad.
  {.section = "tires", .base = "cornering_coefficient_per_rad", .range = Range::kClosed,
   .lo = 0.5, .hi = 50.0, .doc = "cornering stiffness per unit axle load, C_alpha/N [1/rad]"},
  {.section = "tires", .base = "relaxation_length", .kind = QK::kLength, .range = Range::kClosed,
   .lo = 0.01, .hi = 5.0, .doc = "lateral relaxation length (0.3-0.7 m for passenger tires)"},
  {.section = "tires", .base = "standstill_damping_ratio", .range = Range::kClosed, .lo = 0.0,
   .hi = 2.0, .doc = "damping ratio of the lateral tire spring at standstill"},
  {.section = "tires", .base = "damping_fade_speed", .kind = QK::kSpeed, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = kMaxSpeed_mps, .doc = "speed where the standstill damping has faded out"},
  {.section = "tires", .base = "rolling_resistance", .range = Range::kClosed, .lo = 0.0,
   .hi = 0.5, .doc = "c_rr of a car that coasts in a run to rest (no driver section)"},

  // [measured]: every value optional.
  {.section = "measured", .base = "damage_length", .kind = QK::kLength, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxLength_m, .doc = "no longer than the longest vehicle"},
  {.section = "measured", .base = "patch_width", .kind = QK::kLength, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxWidth_m, .doc = "no wider than the widest vehicle"},
  {.section = "measured", .base = "duration", .kind = QK::kTime, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = kMaxTime_s},
  {.section = "measured", .base = "peak_ax", .kind = QK::kAcceleration, .range = Range::kClosed,
   .lo = -kMaxAcceleration_mps2, .hi = kMaxAcceleration_mps2},
  {.section = "measured", .base = "peak_ay", .kind = QK::kAcceleration, .range = Range::kClosed,
   .lo = -kMaxAcceleration_mps2, .hi = kMaxAcceleration_mps2},
  {.section = "measured", .base = "delta_v", .kind = QK::kSpeed, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxSpeed_mps},
  {.section = "measured", .base = "bullet_fx", .kind = QK::kForce, .range = Range::kClosed,
   .lo = -kMaxForce_N, .hi = kMaxForce_N},
  {.section = "measured", .base = "bullet_fy", .kind = QK::kForce, .range = Range::kClosed,
   .lo = -kMaxForce_N, .hi = kMaxForce_N},
  {.section = "measured", .base = "target_fx", .kind = QK::kForce, .range = Range::kClosed,
   .lo = -kMaxForce_N, .hi = kMaxForce_N},
  {.section = "measured", .base = "target_fy", .kind = QK::kForce, .range = Range::kClosed,
   .lo = -kMaxForce_N, .hi = kMaxForce_N},
  {.section = "measured", .base = "crush_depth", .kind = QK::kLength, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxWidth_m, .doc = "no deeper than the widest vehicle"},

  // [solver].
  {.section = "solver", .base = "end_time", .kind = QK::kTime, .range = Range::kOpen, .lo = 0.0,
   .hi = kMaxTime_s, .doc = "a sideswipe and its run-out on the tires end within minutes"},
  {.section = "solver", .base = "rel_tolerance", .range = Range::kClosed, .lo = kMinTolerance,
   .hi = kMaxTolerance},
  {.section = "solver", .base = "abs_tolerance", .range = Range::kClosed, .lo = kMinTolerance,
   .hi = kMaxTolerance},
  {.section = "solver", .base = "max_step", .kind = QK::kTime, .range = Range::kClosed,
   .lo = kMinStep_s, .hi = kMaxTime_s},
  // The output rate's real bound is the sample count (end_time_s * output_hz, checked by the
  // loader); this one only keeps the product finite.
  {.section = "solver", .base = "output", .kind = QK::kFrequency, .range = Range::kClosed,
   .lo = 1.0, .hi = 1e7, .doc = "recording rate; end_time_s * output_hz samples at most 200,000"},
  {.section = "solver", .base = "filter", .kind = QK::kFrequency, .range = Range::kClosed,
   .lo = kMinFrequency_hz, .hi = kMaxFrequency_hz, .doc = "below half the output rate"},
  {.section = "solver", .base = "separation_hold", .kind = QK::kTime, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxTime_s},
  {.section = "solver", .base = "max_steps", .type = VT::kInteger, .range = Range::kClosed,
   .lo = 1.0, .hi = 1e9},
  {.section = "solver", .base = "run_to_rest", .type = VT::kBool,
   .doc = "continue after separation until both vehicles are at rest"},
  {.section = "solver", .base = "rest_time_limit", .kind = QK::kTime, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = kMaxTime_s, .doc = "a run to rest ends this long after separation"},
  {.section = "solver", .base = "start_before_contact", .kind = QK::kTime,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxApproach_s,
   .doc = "the run starts this long before first contact (the approach)"},

  // [scene3d]: the Bullet 3-D scene (scenes/).
  {.section = "scene3d", .base = "mode", .type = VT::kString, .choices = "rigid|suspension"},
  {.section = "scene3d", .base = "rigid_frequency", .kind = QK::kFrequency,
   .range = Range::kClosed, .lo = kMinFrequency_hz, .hi = kMaxFrequency_hz,
   .doc = "heave natural frequency, rigid mode"},
  {.section = "scene3d", .base = "rigid_damping_ratio", .range = Range::kClosed, .lo = 0.0,
   .hi = 2.0},
  {.section = "scene3d", .base = "time_step", .kind = QK::kTime, .range = Range::kClosed,
   .lo = kMinStep_s, .hi = kMaxStep_s},
  {.section = "scene3d", .base = "stick_frequency", .kind = QK::kFrequency,
   .range = Range::kClosed, .lo = kMinFrequency_hz, .hi = kMaxFrequency_hz,
   .doc = "regularised stick: tangential spring frequency"},
  {.section = "scene3d", .base = "stick_damping_ratio", .range = Range::kClosed, .lo = 0.0,
   .hi = 2.0},

  // [suspension]: shared by the 3-D scene's suspension mode and the planar body roll
  // (core/suspension_section.h); the bullet_/target_ keys replace the shared ones for one vehicle.
  {.section = "suspension", .base = "ride_frequency", .kind = QK::kFrequency,
   .range = Range::kClosed, .lo = kMinFrequency_hz, .hi = kMaxFrequency_hz,
   .doc = "heave natural frequency of both vehicles"},
  {.section = "suspension", .base = "bullet_ride_frequency", .kind = QK::kFrequency,
   .range = Range::kClosed, .lo = kMinFrequency_hz, .hi = kMaxFrequency_hz,
   .doc = "heave natural frequency of the bullet"},
  {.section = "suspension", .base = "target_ride_frequency", .kind = QK::kFrequency,
   .range = Range::kClosed, .lo = kMinFrequency_hz, .hi = kMaxFrequency_hz,
   .doc = "heave natural frequency of the target"},
  {.section = "suspension", .base = "damping_ratio", .range = Range::kClosed, .lo = 0.0, .hi = 2.0,
   .doc = "suspension damping ratio of both vehicles"},
  {.section = "suspension", .base = "bullet_damping_ratio", .range = Range::kClosed, .lo = 0.0,
   .hi = 2.0, .doc = "suspension damping ratio of the bullet"},
  {.section = "suspension", .base = "target_damping_ratio", .range = Range::kClosed, .lo = 0.0,
   .hi = 2.0, .doc = "suspension damping ratio of the target"},
  {.section = "suspension", .base = "roll_centre_height_front", .kind = QK::kLength,
   .range = Range::kClosed, .lo = 0.0, .hi = 2.5, .doc = "roll-centre height, front axle"},
  {.section = "suspension", .base = "roll_centre_height_rear", .kind = QK::kLength,
   .range = Range::kClosed, .lo = 0.0, .hi = 2.5, .doc = "roll-centre height, rear axle"},
  {.section = "suspension", .base = "anti_roll_share", .range = Range::kClosed, .lo = 0.0,
   .hi = 0.9, .doc = "share of the roll stiffness from anti-roll bars"},

  // [smac]: the EDSMAC-style crush contact model (analytic/smac_contact.h). All keys are required
  // once the section is given (checked by the loader); restitution C1, C2 keep EDSMAC's inch units.
  {.section = "smac", .base = "defaults", .type = VT::kString,
   .doc = "file whose [smac] keys apply where the scene gives none, relative to the scene"},
  {.section = "smac", .base = "ray_spacing", .kind = QK::kAngle, .range = Range::kClosed,
   .lo = kPi / 180.0, .hi = 5.0 * kPi / 180.0, .doc = "angle between outline rays (EDSMAC 1-5 deg)"},
  {.section = "smac", .base = "bullet_kv", .kind = QK::kQuadraticStiffness,
   .range = Range::kClosed, .lo = kMinKv_N_per_m2, .hi = kMaxQuadratic_N_per_m2,
   .doc = "bullet crush stiffness, force per width per crush"},
  {.section = "smac", .base = "target_kv", .kind = QK::kQuadraticStiffness,
   .range = Range::kClosed, .lo = kMinKv_N_per_m2, .hi = kMaxQuadratic_N_per_m2,
   .doc = "target crush stiffness, force per width per crush"},
  {.section = "smac", .base = "mu", .range = Range::kClosed, .lo = 0.05, .hi = 2.0,
   .doc = "inter-vehicle friction AMU"},
  {.section = "smac", .base = "zetav", .kind = QK::kSpeed, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = kMaxSpeed_mps,
   .doc = "sliding speed below which friction ramps in"},
  {.section = "smac", .base = "restitution_c0", .range = Range::kClosed, .lo = 0.0, .hi = 1.0},
  {.section = "smac", .base = "restitution_c1_per_in", .range = Range::kClosed, .lo = 0.0,
   .hi = 1.0,
   .doc = "C1 of e(d) = C0 - C1*d + C2*d^2, d in inches"},
  {.section = "smac", .base = "restitution_c2_per_in2", .range = Range::kClosed, .lo = 0.0,
   .hi = 1.0,
   .doc = "C2 of e(d), d in inches"},
  {.section = "smac", .base = "collision_step", .kind = QK::kTime, .range = Range::kClosed,
   .lo = kMinStep_s, .hi = kMaxStep_s,
   .doc = "largest step while in contact (DTCOLL)"},
  {.section = "smac", .base = "interface_rays", .type = VT::kString, .choices = "target|bullet",
   .doc = "vehicle whose rays sample the interface (SMAC's V1)"},

  // [effects]: model extensions of the discrepancy workflow (docs/measured-data.md; analytic/).
  {.section = "effects", .base = "rolling_resistance_c_rr", .range = Range::kClosed, .lo = 0.0,
   .hi = 0.2, .doc = "rolling_resistance: -c_rr*W*sign(u), 0 = off"},
  {.section = "effects", .base = "contact_damping", .kind = QK::kDamping,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxDamping_N_s_per_m,
   .doc = "contact_damping: c of k*d + c*dd/dt, 0 = off"},
  {.section = "effects", .base = "progressive_stiffness", .kind = QK::kQuadraticStiffness,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxQuadratic_N_per_m2,
   .doc = "progressive_stiffness: k2 of k1*d + k2*d^2, 0 = off"},
  {.section = "effects", .base = "ku_over_k", .range = Range::kClosed, .lo = 0.0, .hi = 100.0,
   .doc = "contact_hysteresis: unloading slope / loading slope, > 1 (0 = off)"},
  {.section = "effects", .base = "sprung_frequency", .kind = QK::kFrequency,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxFrequency_hz,
   .doc = "sprung_mass_compliance: body-on-wheels frequency, 0 = off"},
  {.section = "effects", .base = "sprung_damping_ratio", .range = Range::kClosed, .lo = 0.0,
   .hi = 2.0, .doc = "sprung_mass_compliance: damping ratio"},
  {.section = "effects", .base = "body_roll", .type = VT::kBool,
   .doc = "body_roll: bodies roll on the [suspension] data"},
  // Generic force terms (core/generic_terms.h), "c*feature + ..." per place they act.
  {.section = "effects", .base = "term_bullet_x", .type = VT::kString, .doc = "bullet x force terms"},
  {.section = "effects", .base = "term_bullet_y", .type = VT::kString, .doc = "bullet y force terms"},
  {.section = "effects", .base = "term_bullet_yaw", .type = VT::kString,
   .doc = "bullet yaw moment terms"},
  {.section = "effects", .base = "term_target_x", .type = VT::kString, .doc = "target x force terms"},
  {.section = "effects", .base = "term_target_y", .type = VT::kString, .doc = "target y force terms"},
  {.section = "effects", .base = "term_target_yaw", .type = VT::kString,
   .doc = "target yaw moment terms"},
  {.section = "effects", .base = "term_contact_normal", .type = VT::kString,
   .doc = "contact normal force terms"},
  {.section = "effects", .base = "term_contact_tangential", .type = VT::kString,
   .doc = "contact tangential force terms"},
  {.section = "effects", .base = "term_contact_friction", .type = VT::kString,
   .doc = "friction-law terms: mu_slide times (1 + terms)"},
  {.section = "effects", .base = "term_bullet_tires", .type = VT::kString,
   .doc = "bullet tire lateral law per axle (replaces grip), capped at mu*load"},
  {.section = "effects", .base = "term_target_tires", .type = VT::kString,
   .doc = "target tire lateral law per axle (replaces grip), capped at mu*load"},
  {.section = "effects", .base = "term_bullet_roll", .type = VT::kString,
   .doc = "bullet roll moment terms (with body_roll)"},
  {.section = "effects", .base = "term_target_roll", .type = VT::kString,
   .doc = "target roll moment terms (with body_roll)"},
  // Effects outside the diagnosis library (synth truths; analytic/generic_force_terms.h).
  {.section = "effects", .base = "braked_target_mu", .range = Range::kClosed, .lo = 0.0, .hi = 1.5,
   .doc = "braked target: -mu_b*W*sign(u) on the target, 0 = off"},
  {.section = "effects", .base = "cornering_coefficient_per_rad", .range = Range::kClosed,
   .lo = 0.0, .hi = 100.0, .doc = "tires with cornering stiffness C/W_axle [1/rad], 0 = off"},
  {.section = "effects", .base = "friction_speed_slope_s_per_m", .range = Range::kClosed,
   .lo = -5.0, .hi = 5.0, .doc = "inter-vehicle friction mu*(1 + slope*|v_s|), 0 = off"},

  // [bullet.driver], [target.driver]: driver inputs (core/driver_inputs.h,
  // docs/driver-inputs.md); read by core/driver_section.cpp, which also takes each number key with
  // `_table` after its unit as a [[t_s, value], ...] table.
  {.section = "driver", .base = "brake", .kind = QK::kAcceleration, .range = Range::kClosed,
   .lo = 0.0, .hi = 2.0 * units::kG_mps2, .doc = "braking demand as a deceleration (brake_g)"},
  {.section = "driver", .base = "brake_front_share", .range = Range::kClosed, .lo = 0.0, .hi = 1.0,
   .doc = "share of the braking force on the front axle (default from the axle loads)"},
  {.section = "driver", .base = "drive_force", .kind = QK::kForce, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxForce_N,
   .doc = "drive force at the driven axle"},
  {.section = "driver", .base = "driven_axle", .type = VT::kString, .choices = "front|rear",
   .doc = "axle the drive force acts at"},
  {.section = "driver", .base = "start", .kind = QK::kTime, .range = Range::kClosed,
   .lo = -kMaxApproach_s, .hi = kMaxTime_s,
   .doc = "the inputs act from this time after first contact (default 0; before it: negative)"},
  {.section = "driver", .base = "end", .kind = QK::kTime, .range = Range::kLowerOpen,
   .lo = -kMaxApproach_s, .hi = kMaxTime_s,
   .doc = "the inputs act until this time (default: the whole run)"},
  {.section = "driver", .base = "steer", .kind = QK::kAngle, .range = Range::kClosed,
   .lo = -0.7, .hi = 0.7,
   .doc = "front-wheel angle, + to the right (brush tires; at most 40 deg of lock)"},
  {.section = "driver", .base = "brakes_locked", .type = VT::kBool,
   .doc = "all wheels locked: each axle slides at mu times its load"},

  // [impulse]: the impulse-momentum model (analytic/impulse_impact.h, docs/impulse-model.md).
  {.section = "impulse", .base = "restitution", .range = Range::kClosed, .lo = 0.0, .hi = 1.0,
   .doc = "normal restitution at the impulse centre, 0 = plastic"},
  {.section = "impulse", .base = "ratio_mode", .type = VT::kString, .choices = "sliding|sticking",
   .doc = "impulse ratio: sliding at mu, or the ratio that stops the tangential slip"},
  {.section = "impulse", .base = "mu", .range = Range::kClosed, .lo = 0.0, .hi = 2.0,
   .doc = "inter-vehicle friction of the sliding ratio (default contact.mu_slide)"},
};
// clang-format on

constexpr std::array<std::string_view, 12> kSections{
    "bullet", "target",  "impact",     "contact", "tires",   "measured",
    "solver", "scene3d", "suspension", "smac",    "effects", "impulse"};
// [uncertainty] is neither: its keys are --set paths, read by core/uncertainty_section.cpp.
constexpr std::array<std::string_view, 0> kReserved{};

bool InSection(const KeySpec& spec, std::string_view section) {
  if (spec.section == section) return true;
  return spec.section == "vehicle" && (section == "bullet" || section == "target");
}

std::string FormatBound(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

}  // namespace

std::span<const KeySpec> SceneSchema() { return kSchema; }

bool InSpecRange(const KeySpec& spec, double si) {
  if (!std::isfinite(si)) return false;
  switch (spec.range) {
    case Range::kClosed:
      return si >= spec.lo && si <= spec.hi;
    case Range::kOpen:
      return si > spec.lo && si < spec.hi;
    case Range::kLowerOpen:
      return si > spec.lo && si <= spec.hi;
    case Range::kUpperOpen:
      return si >= spec.lo && si < spec.hi;
  }
  return false;
}

bool IsNumeric(const KeySpec& spec) {
  return spec.type == VT::kNumber || spec.type == VT::kInteger || spec.type == VT::kNumberArray;
}

std::span<const std::string_view> SceneSections() { return kSections; }
std::span<const std::string_view> ReservedSections() { return kReserved; }

KeyMatch MatchKey(std::string_view section, std::string_view key) {
  KeyMatch match;
  // Exact names: dimensionless numbers, strings, integers.
  for (const KeySpec& spec : kSchema) {
    if (InSection(spec, section) && spec.kind == QuantityKind::kDimensionless && spec.base == key) {
      match.spec = &spec;
      return match;
    }
  }
  // `<base>_<unit>`: the longest base that prefixes the key.
  for (const KeySpec& spec : kSchema) {
    if (!InSection(spec, section) || spec.kind == QuantityKind::kDimensionless) continue;
    if (key.size() <= spec.base.size() + 1 || !key.starts_with(spec.base) ||
        key[spec.base.size()] != '_') {
      continue;
    }
    if (match.spec != nullptr && match.spec->base.size() >= spec.base.size()) continue;
    match.spec = &spec;
    match.suffix = std::string(key.substr(spec.base.size() + 1));
  }
  if (match.spec != nullptr) {
    match.unknown_unit = !units::ToSiFactor(match.spec->kind, match.suffix).has_value();
  }
  return match;
}

std::string ExpectedRange(const KeySpec& spec, std::string_view suffix) {
  const std::string kind(units::KindName(spec.kind));
  const std::string article = (kind.front() == 'a' || kind.front() == 'i') ? "an " : "a ";
  const std::string unit = suffix.empty() ? "" : " " + std::string(suffix);
  auto bound = [&](double si) {
    return FormatBound(suffix.empty() ? si : units::FromSi(si, spec.kind, suffix));
  };
  const bool lower_open = spec.range == Range::kOpen || spec.range == Range::kLowerOpen;
  const bool upper_open = spec.range == Range::kOpen || spec.range == Range::kUpperOpen;
  return article + kind + " in " + (lower_open ? "(" : "[") + bound(spec.lo) + ", " +
         bound(spec.hi) + (upper_open ? ")" : "]") + unit;
}

std::string KeyList(std::string_view section) {
  std::string list;
  for (const KeySpec& spec : kSchema) {
    if (!InSection(spec, section)) continue;
    if (!list.empty()) list += ", ";
    list += spec.base;
    if (spec.kind != QuantityKind::kDimensionless) list += "_<unit>";
  }
  return list;
}

}  // namespace sideswipe::core
