// The paper's own results (data/reference/paper_results.toml: tuned stiffness range, peak a_x
// errors, Table 4 force errors and fitted friction, the k 100 -> 150 lbf/in effect, and its EDSMAC
// results: the mean errors and the Table 5 rows), read so that reports can set the rig's figures
// beside the paper's; nothing of it is hard-coded. Not a scene file; loaded with toml++ here and in
// scenario_loader.cpp only.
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

/// The paper's linear-spring-model results (status "paper" in the file unless noted there).
struct PaperReference {
  std::string source_file;                   ///< File read.
  double tuned_k_min_lbf_per_in = 0.0;       ///< Low end of the tuned k of six tests [lbf/in].
  double tuned_k_max_lbf_per_in = 0.0;       ///< High end [lbf/in].
  double tuned_k_O3_lbf_per_in = 0.0;        ///< Test O3's tuned k [lbf/in].
  double peak_ax_mean_error = 0.0;           ///< Signed mean error of target peak a_x [-].
  double peak_ax_mean_abs_error = 0.0;       ///< Mean absolute error [-].
  double peak_lateral_force_error_M2 = 0.0;  ///< Fig. 12 peak lateral force error, M2 [-].
  double peak_lateral_force_error_M4 = 0.0;  ///< Fig. 12, M4 [-].
  double k_100_to_150_effect = 0.0;          ///< Rise of peak accelerations, k 100 -> 150 [-].
  double mu_slide_M2 = 0.0;                  ///< Table 4 friction fitted from M2's forces [-].
  double mu_slide_M4 = 0.0;                  ///< Table 4, M4 [-].
  std::optional<EdsmacReference> edsmac;     ///< [edsmac], when the file has it.
};

/// Reads `path`; nullopt when the file does not exist. Throws InputError naming the file and key
/// when it exists but a value is missing or not a number.
std::optional<PaperReference> LoadPaperReference(const std::string& path);

}  // namespace sideswipe::core
