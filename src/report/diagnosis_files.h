// Output of a diagnosis (issue 7 "Output"): DIR/diagnosis.json with {"effect", "effects",
// "parameters", "gap_before", "gap_after", "candidates", ...} and DIR/REPORT.md with the
// disagreement per channel (gap, peak error, peak timing), the windows above the noise, the
// candidate table with its evidence, and gnuplot overlays of data, base model and final model
// (DIR/overlay_<channel>.png; scalars: a table of the quantities before and after).
#pragma once

#include <filesystem>
#include <string>

#include "diagnose/diagnosis.h"

namespace sideswipe::report {

/// The verdict in one line: "explained (...)" or "UNEXPLAINED: ..., channels ..., windows ...".
std::string VerdictText(const diagnose::Adequacy& a);

/// The JSON summary.
std::string DiagnosisJson(const diagnose::DiagnosisResult& result);

/// The candidate table in Markdown (shared with the reproduce report).
std::string CandidateTable(const diagnose::DiagnosisResult& result);

/// Writes diagnosis.json, final_scene.toml, REPORT.md and the overlay plots into `dir` (created).
/// Returns the plotting problems (empty when every plot was drawn); throws InputError when `dir`
/// cannot be written.
std::string WriteDiagnosis(const diagnose::DiagnosisResult& result,
                           const std::filesystem::path& dir);

}  // namespace sideswipe::report
