// The `case new` subcommand (see case_command.h): a case file to fill in, every value with its
// status and what it means, loadable as written.
#include <filesystem>
#include <iostream>

#include "cli/case_command.h"
#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/output_file.h"
#include "core/quoted_string.h"
#include "core/scenario_loader.h"
#include "core/scene_id.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;

/// `file` relative to the folder of `out` (generic separators), checked to exist.
std::string RelativeTo(const std::string& file, const fs::path& out, const std::string& flag) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw core::InputError(flag, core::QuotedString(file), "an existing file");
  }
  const fs::path base = fs::absolute(out).parent_path();
  const std::string relative = fs::relative(fs::absolute(file), base).generic_string();
  if (!core::IsValidUtf8(relative)) {
    throw core::InputError(flag, core::QuotedString(file),
                           "a path in UTF-8 (TOML holds UTF-8 only)");
  }
  return relative;
}

}  // namespace

std::string CaseTemplateText(const CaseNewOptions& o) {
  core::RequireSceneId("--id", o.id);  // the case's id names its output folder out/<id>
  if (!core::IsValidUtf8(o.out)) {
    throw core::InputError("--out", core::QuotedString(o.out), "a file name in UTF-8");
  }
  const fs::path out(o.out);
  const std::string bullet = RelativeTo(o.bullet, out, "--bullet");
  const std::string target = RelativeTo(o.target, out, "--target");
  const fs::path data(o.data_dir);
  const std::string uncertainty =
      RelativeTo((data / "uncertainty/defaults.toml").string(), out, "--data");
  const std::string smac = RelativeTo((data / "smac/edsmac_defaults.toml").string(), out, "--data");
  const core::VehicleParams b = core::LoadVehicle(o.bullet);
  const core::VehicleParams t = core::LoadVehicle(o.target);
  std::string s;
  // Every string goes in as an escaped TOML basic string, every free text in a comment with its
  // control characters escaped: no name or path can add keys or break the file.
  s += "# Case file written by `sideswipe case new` (docs/case.md). Fill in what the case gives\n"
       "# and mark each value's status after it: measured (on the vehicles or the scene),\n"
       "# estimate (by a stated rule, name it) or assumed. Run it with\n"
       "#   sideswipe case " +
       core::CommentText(o.out) + " --out out/" + o.id + "\n";
  s += "id = " + core::QuotedString(o.id) + "\n";
  s += "title = " + core::QuotedString(b.name + " sideswipes " + t.name) +
       "  # assumed: describe the case\n\n";
  s += "[bullet]   # the striking vehicle\nvehicle = " + core::QuotedString(bullet) + "\n\n";
  s += "[target]   # the struck vehicle\nvehicle = " + core::QuotedString(target) + "\n\n";
  s +=
      "[impact]\n"
      "struck_side = \"left\"        # assumed: side of the struck car that carries the damage\n"
      "bullet_corner = \"front\"     # assumed: front or rear corner of the striking car\n"
      "contact_point_x_m = 0.0     # estimate: start of the damage along the struck side, from "
      "the struck car's CG, forward +\n"
      "approach_angle_deg = 15.0   # estimate: angle between the cars' headings; [uncertainty] "
      "draws it\n"
      "approach_speed_kph = 8.0    # assumed: only the first guess; the reconstruction solves "
      "it\n"
      "target_speed_kph = 0.0      # measured: struck car's speed (0 at rest, e.g. at a light)\n\n";
  s += "[contact]\n"
       "law = \"linear\"              # assumed: the paper's linear contact spring\n"
       "stiffness_lbf_per_in = 125.0  # estimate: middle of the paper's 100-150 lbf/in; "
       "[uncertainty] draws it\n"
       "mu_slide = 0.5              # estimate: friction between the two bodies\n\n";
  s += "[tires]\nmu = 0.7                    # estimate: tire-road friction (dry asphalt "
       "0.7-0.9)\n\n";
  s += "[measured]\n"
       "damage_length_m = 1.0       # measured: length of the damage on the struck side "
       "(REQUIRED, replace)\n"
       "patch_width_m = 0.15        # measured: width of the contact patch on the striking car\n"
       "# delta_v_kph = 4.0         # measured: struck car's delta-V (event data recorder), "
       "checked against the model\n"
       "# peak_ax_g = 0.2           # measured: struck car's peak longitudinal acceleration\n"
       "# crush_depth_in = 0.5      # measured: residual crush on the struck side\n\n";
  s += "# [evidence]               # measured items with their uncertainty, for the posterior\n"
       "#                              reconstruction (docs/reconstruction.md \"Evidence\")\n"
       "# target_delta_v_kph = { value = 4.0, sd = 0.5 }\n\n";
  s += "[effects]\n"
       "# braked_target_mu = 0.7    # measured/assumed: the struck car held on its brakes "
       "(longitudinal tire force)\n\n";
  s += "[smac]                      # the crush model's inputs (its answer beside the spring "
       "model's)\n"
       "defaults = " +
       core::QuotedString(smac) +
       "\n"
       "bullet_kv_lbf_per_in2 = 95.0  # estimate: generic frontal crush stiffness\n"
       "target_kv_lbf_per_in2 = 95.0  # estimate: generic side crush stiffness\n\n";
  s += "[uncertainty]               # the ranges the reconstruction draws from\n"
       "defaults = " +
       core::QuotedString(uncertainty) +
       "\n"
       "# \"impact.approach_angle_deg\" = [10.0, 20.0]\n"
       "# \"tires.mu\" = { plus_minus = 0.1 }\n"
       "# \"measured.patch_width_m\" = [0.10, 0.20]\n";
  return s;
}

int RunCaseNew(const CaseNewOptions& options) {
  if (options.out.empty()) throw core::InputError("--out", "nothing", "the case file to write");
  core::OutputFile file(
      options.out, OutputRequestFor("case new", options.force, {options.bullet, options.target}));
  const std::string text = CaseTemplateText(options);
  file.Write(text);
  // The template loads as it is (checked before it is put in place): a failure here is a bug in
  // the template.
  core::LoadScenario(file.partial().string());
  file.Commit();
  std::cout << "wrote " << options.out << "\n";
  return 0;
}

}  // namespace sideswipe::cli
