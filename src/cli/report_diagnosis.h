// The discrepancy workflow's section of the reproduction report (issue 7): the Bullet scene in
// suspension mode diagnosed against the planar base model; the paper's seven tests diagnosed on
// their measured scalars (Table 3; Table 4 for M2 and M4), with the gap before and after per
// quantity and whether the workflow agrees with the authors' two-degree-of-freedom body; and a set
// of generated hidden-effect cases with the tally (named correctly out of total) and the gap
// before and after. Writes OUT/diagnosis/tally.csv, OUT/diagnosis/paper_tests.csv and the full
// diagnosis (JSON, REPORT.md, overlays) of the Bullet case into OUT/diagnosis/bullet_suspension/.
#pragma once

#include <string>

#include "cli/reproduce_report.h"

namespace sideswipe::cli {

/// Appends the section (about 30-60 s of diagnoses on 2 cores).
void AppendDiagnosisSection(const ReproduceResults& results, std::string& markdown);

}  // namespace sideswipe::cli
