// Reader of the paper's reference results (see paper_reference.h).
#include "core/paper_reference.h"

#include <toml++/toml.h>

#include <filesystem>
#include <utility>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

/// The number at `node`; `where` ("file: key") names it in the error.
double NumberAt(const toml::node_view<const toml::node>& node, const std::string& where) {
  if (const std::optional<double> value = node.value<double>()) return *value;
  throw InputError(where, node ? "a non-number" : "nothing", "a number");
}

double Number(const toml::table& root, const std::string& path, const std::string& file) {
  return NumberAt(root.at_path(path), file + ": " + path);
}

/// Reads [edsmac] of the reference file.
EdsmacReference ReadEdsmac(const toml::table& root, const std::string& path) {
  EdsmacReference ref;
  ref.source_file = path;
  const toml::node_view<const toml::node> edsmac = std::as_const(root)["edsmac"];
  ref.peak_ax_overprediction_mean = NumberAt(edsmac["peak_ax_overprediction_mean"],
                                             path + ": edsmac.peak_ax_overprediction_mean");
  ref.damage_length_underprediction_mean =
      NumberAt(edsmac["damage_length_underprediction_mean"],
               path + ": edsmac.damage_length_underprediction_mean");
  if (const toml::array* rows = edsmac["table5"].as_array()) {
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const toml::node_view<const toml::node> row{rows->get(i)};
      const std::string where = path + ": edsmac.table5[" + std::to_string(i) + "].";
      EdsmacDamageRow r;
      r.id = row["id"].value_or(std::string());
      if (r.id.empty()) throw InputError(where + "id", "missing", "a test id");
      r.crush_exp_in = NumberAt(row["crush_exp_in"], where + "crush_exp_in");
      r.crush_edsmac_in = NumberAt(row["crush_edsmac_in"], where + "crush_edsmac_in");
      r.length_exp_in = NumberAt(row["length_exp_in"], where + "length_exp_in");
      r.length_edsmac_in = NumberAt(row["length_edsmac_in"], where + "length_edsmac_in");
      ref.table5.push_back(r);
    }
  }
  return ref;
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
  if (root.contains("edsmac")) r.edsmac = ReadEdsmac(root, path);
  return r;
}

}  // namespace sideswipe::core
