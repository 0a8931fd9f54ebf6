// Reader of the paper's EDSMAC results (see edsmac_reference.h).
#include "core/edsmac_reference.h"

#include <toml++/toml.h>

#include <filesystem>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

double NumberAt(const toml::node_view<const toml::node>& node, const std::string& where) {
  if (const std::optional<double> v = node.value<double>()) return *v;
  throw InputError(where, "missing or not a number", "a number");
}

}  // namespace

std::optional<EdsmacReference> LoadEdsmacReference(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ": TOML syntax error: " + std::string(e.description()));
  }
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

}  // namespace sideswipe::core
