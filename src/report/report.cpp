// The reproduce report (see report.h).
#include "report/report.h"

#include <iostream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "report/animation_section.h"
#include "report/benchmark_section.h"
#include "report/calibration_section.h"
#include "report/contact_end_section.h"
#include "report/braking_section.h"
#include "report/crush_section.h"
#include "report/diagnosis_section.h"
#include "report/edsmac_speed_section.h"
#include "report/impulse_section.h"
#include "report/scene3d_section.h"
#include "report/series_section.h"
#include "report/staged_tests_section.h"
#include "report/study_sections.h"

namespace sideswipe::report {

std::vector<ReportSection> ReportSections() {
  return {
      {AppendHeaderSection, WriteStagedTestFiles},
      {AppendTunedStiffnessSection, WriteStudyFiles},
      {AppendTunedComparisonSection, nullptr},
      {AppendBumperForceSection, nullptr},
      {AppendModelLimitsSection, nullptr},
      {AppendSpeedAngleSection, nullptr},
      {AppendSensitivitySection, nullptr},
      {AppendReconstructionSection, nullptr},
      {AppendCalibrationSection, nullptr},
      {AppendOverviewSection, nullptr},
      {AppendPerTestSection, nullptr},
      {AppendConventionsSection, nullptr},
      {AppendAnimationSection, nullptr},
      {AppendCrushComparisonSection, WriteCrushFiles},
      {AppendEdsmacSpeedSection, WriteEdsmacSpeedFiles},
      {AppendImpulseComparisonSection, nullptr},
      {AppendBrakingSection, WriteBrakingFiles},
      {AppendContactEndSection, nullptr},
      {AppendScene3dSection, nullptr},
      {AppendBenchmarkSection, WriteBenchmarkFiles},
      {AppendDiagnosisSection, WriteDiagnosisFiles},
      {AppendSeriesSection, nullptr},
  };
}

std::string BuildReport(const ReportInput& input) {
  std::string markdown;
  for (const ReportSection& section : ReportSections()) section.markdown(input, markdown);
  return markdown;
}

void WriteReport(const std::filesystem::path& out, ReportInput input) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw core::InputError(out.string() + ": cannot create folder (" + ec.message() + ")");
  for (const ReportSection& section : ReportSections()) {
    if (!section.files) continue;
    for (const std::string& w : section.files(input, out)) {
      std::cerr << "sideswipe: warning: " << w << "\n";
      input.plot_warnings.push_back(w);
    }
  }
  core::WriteFileAtomically(out / "REPORT.md", BuildReport(input));
}

}  // namespace sideswipe::report
