// The paper's EDSMAC results (data/reference/paper_results.toml [edsmac] and its Table 5 rows
// [[edsmac.table5]]): the mean errors of EDSMAC's peak target a_x and damage length, and per test
// the crush depth and damage length measured and predicted by EDSMAC. Read so that the crush
// model's comparison can set its numbers beside EDSMAC's; nothing of it is hard-coded.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sideswipe::core {

/// One row of the paper's Table 5 (values in the paper's inches).
struct EdsmacDamageRow {
  std::string id;                 ///< Test, e.g. "O3".
  double crush_exp_in = 0.0;      ///< Crush depth measured [in].
  double crush_edsmac_in = 0.0;   ///< Crush depth predicted by EDSMAC [in].
  double length_exp_in = 0.0;     ///< Damage length measured [in].
  double length_edsmac_in = 0.0;  ///< Damage length predicted by EDSMAC [in].
};

struct EdsmacReference {
  std::string source_file;
  double peak_ax_overprediction_mean = 0.0;         ///< e.g. 0.83 for +83 % [-].
  double damage_length_underprediction_mean = 0.0;  ///< e.g. 0.50 for -50 % [-].
  std::vector<EdsmacDamageRow> table5;

  /// The Table 5 row of test `id`, or nullptr.
  const EdsmacDamageRow* Row(const std::string& id) const {
    for (const EdsmacDamageRow& r : table5) {
      if (r.id == id) return &r;
    }
    return nullptr;
  }
};

/// Reads `path`; nullopt when the file does not exist. Throws InputError naming the file and key
/// when a value is missing or not a number.
std::optional<EdsmacReference> LoadEdsmacReference(const std::string& path);

}  // namespace sideswipe::core
