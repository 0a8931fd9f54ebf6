// Reader of the paper's reference results (see paper_reference.h).
#include "core/paper_reference.h"

#include <toml++/toml.h>

#include <filesystem>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

double Number(const toml::table& root, const std::string& path, const std::string& file) {
  const toml::node_view<const toml::node> node = root.at_path(path);
  if (const std::optional<double> value = node.value<double>()) return *value;
  throw InputError(file + ": " + path, node ? "a non-number" : "nothing", "a number");
}

}  // namespace

std::optional<PaperReference> LoadPaperReference(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  PaperReference r;
  r.source_file = path;
  const std::string model = "linear_spring_model.";
  const toml::array* range = root.at_path(model + "tuned_k_lbf_per_in").as_array();
  if (!range || range->size() != 2 || !(*range)[0].value<double>() ||
      !(*range)[1].value<double>()) {
    throw InputError(path + ": " + model + "tuned_k_lbf_per_in", "a bad value",
                     "an array of two numbers [low, high]");
  }
  r.tuned_k_min_lbf_per_in = *(*range)[0].value<double>();
  r.tuned_k_max_lbf_per_in = *(*range)[1].value<double>();
  r.tuned_k_O3_lbf_per_in = Number(root, model + "tuned_k_O3_lbf_per_in", path);
  r.peak_ax_mean_error = Number(root, model + "peak_ax_mean_error", path);
  r.peak_ax_mean_abs_error = Number(root, model + "peak_ax_mean_abs_error", path);
  r.peak_lateral_force_error_M2 = Number(root, model + "peak_lateral_force_error_M2", path);
  r.peak_lateral_force_error_M4 = Number(root, model + "peak_lateral_force_error_M4", path);
  r.k_100_to_150_effect = Number(root, model + "k_100_to_150_effect", path);
  r.mu_slide_M2 = Number(root, "bumper_friction.mu_slide_M2", path);
  r.mu_slide_M4 = Number(root, "bumper_friction.mu_slide_M4", path);
  return r;
}

}  // namespace sideswipe::core
