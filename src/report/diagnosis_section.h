// The discrepancy workflow's section of the report (issue 7), formatted from the diagnosis cases
// (diagnose/reproduction_diagnosis.h): the Bullet scene in suspension mode diagnosed against the
// planar base; the paper's seven tests on their measured scalars (Table 3; Table 4 for M2 and M4),
// with the gap before and after per quantity and whether the workflow agrees with the authors'
// two-degree-of-freedom body; the generated hidden-effect cases with the tally. Writes
// OUT/diagnosis/tally.csv, OUT/diagnosis/paper_tests.csv and the Bullet case's full diagnosis
// (JSON, REPORT.md, overlays) into OUT/diagnosis/bullet_suspension/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"

namespace sideswipe::report {

/// Appends the section.
void AppendDiagnosisSection(const ReportInput& input, std::string& markdown);

/// paper_tests.csv's and tally.csv's texts.
std::string DiagnosisPaperTestsCsv(const diagnose::ReproductionDiagnosis& diagnosis);
std::string DiagnosisTallyCsv(const diagnose::ReproductionDiagnosis& diagnosis);

/// The files under OUT/diagnosis/; returns the plotting problems of the Bullet case.
std::vector<std::string> WriteDiagnosisFiles(const ReportInput& input,
                                             const std::filesystem::path& out);

}  // namespace sideswipe::report
