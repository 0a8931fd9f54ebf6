// The diagnosis cases of `sideswipe reproduce` (issue 7): the Bullet scene in suspension mode made
// measured-like and diagnosed against the planar base; each staged test diagnosed on its measured
// scalars; and a fixed set of generated hidden-effect cases (each with a seed different from the
// proof tests'), with whether the workflow named the hidden effect. Plain values; the report
// (src/report/diagnosis_section.h) formats them and writes the Bullet case's full diagnosis.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "diagnose/diagnosis.h"
#include "studies/scene_run.h"

namespace sideswipe::diagnose {

/// A generated case: test, hidden effect and its parameters, seed, whether offsets are added.
struct GeneratedCase {
  std::string test;
  std::string effect;
  std::vector<std::pair<std::string, double>> params;
  std::uint64_t seed = 0;
  bool offset = true;
};

/// One diagnosis of the set, or why it failed.
struct CaseDiagnosis {
  std::string id;  ///< Test the case is built on.
  std::optional<DiagnosisResult> result;
  std::string error;  ///< Why it failed (empty when `result` holds).
};

/// A generated case with its diagnosis.
struct GeneratedDiagnosis {
  GeneratedCase spec;
  CaseDiagnosis diagnosis;
  /// The hidden effect was named, and nothing else.
  bool Correct() const {
    return diagnosis.result && diagnosis.result->effect == spec.effect &&
           diagnosis.result->effects.size() <= 1;
  }
};

struct ReproductionDiagnosis {
  std::string suspension_test = "O4";  ///< Test of the Bullet suspension case.
  /// The Bullet suspension case; nullopt when its test did not run.
  std::optional<CaseDiagnosis> suspension;
  std::vector<CaseDiagnosis> paper_tests;     ///< Each staged test on its scalars, in test order.
  std::vector<GeneratedDiagnosis> generated;  ///< Cases whose test ran, in the fixed order.
  double seconds = 0.0;                       ///< Wall time of all the diagnoses [s].
  /// No case ran: `reproduce --quick` leaves the diagnoses out (docs/architecture.md).
  bool left_out = false;
};

/// The fixed set of generated cases.
const std::vector<GeneratedCase>& ReproductionGeneratedCases();

/// Runs every diagnosis on the successful spring runs `runs` (their scenes). Never throws for a
/// case that fails: it carries the message.
ReproductionDiagnosis RunReproductionDiagnosis(const std::vector<studies::SceneRun>& runs);

}  // namespace sideswipe::diagnose
