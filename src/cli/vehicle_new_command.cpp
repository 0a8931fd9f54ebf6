// The `vehicle new` subcommand (see vehicle_new_command.h).
#include "cli/vehicle_new_command.h"

#include <cmath>
#include <iostream>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/estimation_rules.h"
#include "core/output_file.h"
#include "core/quoted_string.h"
#include "core/scenario_loader.h"

namespace sideswipe::cli {
namespace {

void RequireInside(double value, double lo, double hi, const char* flag, const char* what) {
  if (!(value > lo) || !(value < hi)) {
    throw core::InputError(flag, Format("%g", value), Format("%s in (%g, %g)", what, lo, hi));
  }
}

/// Free text of flag `flag` that goes into the file: TOML holds UTF-8 only.
void RequireUtf8(const std::string& text, const char* flag) {
  if (!core::IsValidUtf8(text)) {
    throw core::InputError(flag, core::QuotedString(text), "text in UTF-8");
  }
}

class VehicleText {
 public:
  void Given(const char* key, double value, const char* format, const std::string& source) {
    Line(key, Format(format, value), "spec: " + source);
  }
  void Estimated(const char* key, double value, const char* format, const core::EstimationRule& r,
                 const std::string& detail) {
    Line(key, Format(format, value), "estimate: " + r.rule + detail);
  }
  void Line(const char* key, const std::string& value, const std::string& comment) {
    text_ += Format("%-22s = %-10s # %s\n", key, value.c_str(), core::CommentText(comment).c_str());
  }
  std::string text_;
};

}  // namespace

std::string VehicleFileText(const VehicleNewOptions& o) {
  RequireInside(o.mass_kg, 100.0, 40000.0, "--mass-kg", "a vehicle mass [kg]");
  RequireInside(o.length_m, 1.0, 20.0, "--length-m", "an overall length [m]");
  RequireInside(o.width_m, 0.5, 3.0, "--width-m", "an overall width [m]");
  RequireInside(o.wheelbase_m, 0.5, o.length_m, "--wheelbase-m",
                "a wheelbase shorter than the length [m]");
  const core::EstimationRules rules = core::LoadEstimationRules(o.rules);
  RequireUtf8(o.name, "--name");
  RequireUtf8(o.source, "--source");
  VehicleText v;
  // Free text in comments has its control characters escaped, so no flag can end a comment line.
  v.text_ = "# " + core::CommentText(o.name) +
            ": written by `sideswipe vehicle new` (docs/case.md).\n" +
            "# Status of each value: spec = given (" + core::CommentText(o.source) + ");\n" +
            "# estimate = by the rule named, with the constants of " + core::CommentText(o.rules) +
            " and their sources.\n# Replace an estimate by a measured value when you have one, "
            "and change its status.\n";
  v.text_ += "name = " + core::QuotedString(o.name) + "\n";
  const double m = o.mass_kg, L = o.length_m, W = o.width_m, WB = o.wheelbase_m;
  v.Given("mass_kg", m, "%.1f", o.source);
  v.Given("length_m", L, "%.3f", o.source);
  v.Given("width_m", W, "%.3f", o.source);
  v.Given("wheelbase_m", WB, "%.3f", o.source);

  double H = 0.0;
  if (o.height_m) {
    RequireInside(*o.height_m, 0.5, 5.0, "--height-m", "an overall height [m]");
    H = *o.height_m;
    v.Given("height_m", H, "%.3f", o.source);
  } else {
    const auto& r = rules.At("height_over_width");
    H = r.value * W;
    v.Estimated("height_m", H, "%.3f", r, Format(", f = %g", r.value));
  }

  double f = 0.0;
  if (o.front_weight_fraction) {
    RequireInside(*o.front_weight_fraction, 0.2, 0.8, "--front-weight-fraction",
                  "a front axle share of the weight");
    f = *o.front_weight_fraction;
  } else {
    f = rules.At("front_weight_fraction").value;
  }
  const double a = WB * (1.0 - f), b = WB - a;
  {
    const auto& r = rules.At("front_weight_fraction");
    v.Line("cg_to_front_axle_m", Format("%.3f", a),
           std::string(o.front_weight_fraction ? "spec" : "estimate") + ": " + r.rule +
               Format(", f = %g", f) + (o.front_weight_fraction ? " (" + o.source + ")" : ""));
  }

  if (o.front_overhang_m) {
    RequireInside(*o.front_overhang_m, 0.0, L - WB, "--front-overhang-m",
                  "a front overhang inside length - wheelbase [m]");
    v.Given("front_overhang_m", *o.front_overhang_m, "%.3f", o.source);
  } else {
    const auto& r = rules.At("front_overhang_fraction");
    v.Estimated("front_overhang_m", r.value * (L - WB), "%.3f", r, Format(", f = %g", r.value));
  }

  if (o.track_m) {
    RequireInside(*o.track_m, 0.3, W, "--track-m", "a track narrower than the width [m]");
    v.Given("track_front_m", *o.track_m, "%.3f", o.source);
    v.Given("track_rear_m", *o.track_m, "%.3f", o.source);
  } else {
    const auto& r = rules.At("track_fraction");
    v.Estimated("track_front_m", r.value * W, "%.3f", r, Format(", f = %g", r.value));
    v.Estimated("track_rear_m", r.value * W, "%.3f", r, Format(", f = %g", r.value));
  }

  if (o.cg_height_m) {
    RequireInside(*o.cg_height_m, 0.1, H, "--cg-height-m", "a CG height below the roof [m]");
    v.Given("cg_height_m", *o.cg_height_m, "%.3f", o.source);
  } else {
    const auto& r = rules.At("cg_height_fraction");
    v.Estimated("cg_height_m", r.value * H, "%.3f", r, Format(", f = %g", r.value));
  }

  const auto& yaw = rules.At("yaw_dynamic_index");
  const double i_yaw = yaw.value * m * a * b;
  v.Estimated("yaw_inertia_kgm2", i_yaw, "%.0f", yaw,
              Format(" = %g * %.0f * %.3f * %.3f", yaw.value, m, a, b));
  const auto& roll = rules.At("roll_inertia_factor");
  v.Estimated("roll_inertia_kgm2", roll.value * m * (W * W + H * H) / 12.0, "%.0f", roll,
              Format(", factor = %g", roll.value));
  const auto& pitch = rules.At("pitch_over_yaw");
  v.Estimated("pitch_inertia_kgm2", pitch.value * i_yaw, "%.0f", pitch,
              Format(", ratio = %g", pitch.value));

  v.text_ += "# 3-D scene only (scenes/): the chassis box and the wheels.\n";
  const auto& body = rules.At("body_height_fraction");
  v.Estimated("body_height_m", body.value * H, "%.3f", body, Format(", f = %g", body.value));
  const auto& sill = rules.At("ground_clearance_fraction");
  v.Estimated("ground_clearance_m", sill.value * H, "%.3f", sill, Format(", f = %g", sill.value));
  if (o.wheel_radius_m) {
    RequireInside(*o.wheel_radius_m, 0.1, 1.0, "--wheel-radius-m", "a loaded tire radius [m]");
    v.Given("wheel_radius_m", *o.wheel_radius_m, "%.3f", o.source);
  } else {
    const auto& r = rules.At("wheel_radius_fraction");
    v.Estimated("wheel_radius_m", r.value * H, "%.3f", r, Format(", f = %g", r.value));
  }
  return v.text_;
}

int RunVehicleNew(const VehicleNewOptions& options) {
  if (options.out.empty()) throw core::InputError("--out", "nothing", "the vehicle file to write");
  core::OutputFile file(options.out,
                        OutputRequestFor("vehicle new", options.force, {options.rules}));
  const std::string text = VehicleFileText(options);
  file.Write(text);
  // The file must load as every vehicle file does (checked before it is put in place); a failure
  // here is a bug in the rules.
  const core::VehicleParams loaded = core::LoadVehicle(file.partial().string());
  file.Commit();
  std::cout << "wrote " << options.out << " (" << core::QuotedString(loaded.name)
            << Format(": yaw inertia %.0f kg m^2, CG %.3f m behind the front axle)\n",
                      loaded.yaw_inertia_kgm2, loaded.cg_to_front_axle_m);
  return 0;
}

}  // namespace sideswipe::cli
