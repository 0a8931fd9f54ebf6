// Impulse-model report section (see report_impulse.h).
#include "report/impulse_section.h"

#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::Format;
using core::units::kG_mps2;
using core::units::kKph_mps;

std::string Kph(const std::optional<double>& v_mps) {
  return v_mps ? Format("%.2f", *v_mps / kKph_mps) : "-";
}

}  // namespace

std::string ImpulseComparisonMarkdown(const studies::ImpulseComparison& c) {
  std::string md = "## Impulse-momentum model beside the spring model\n\n";
  md += Format(
      "`--model impulse` (docs/impulse-model.md) treats the sideswipe as one instantaneous impulse "
      "at the first-contact point (Brach's planar impact mechanics, restitution %.1f, crush plane "
      "along the struck side), then lets both cars roll on their tires. Target delta-V in km/h; "
      "the impulse at ratio mu = %.2f and at the ratio that stops the slip along the side "
      "(sticking).\n\n",
      c.restitution, c.mu);
  md +=
      "| test | test | spring | impulse mu | impulse sticking | sticking ratio | spring peak a_x "
      "g | test peak a_x g | spring t common s | test duration s |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const studies::ImpulseComparisonRow& r : c.rows) {
    md += Format("| %s | %s | %.2f | %.2f | %.2f | %.2f | %.3f | %s | %.3f | %s |\n", r.id.c_str(),
                 Kph(r.test_delta_v_mps).c_str(), r.spring_delta_v_mps / kKph_mps,
                 r.sliding_delta_v_mps / kKph_mps, r.sticking_delta_v_mps / kKph_mps,
                 r.sticking_ratio, r.spring_peak_ax_mps2 / kG_mps2,
                 r.test_peak_ax_mps2 ? Format("%.2f", *r.test_peak_ax_mps2 / kG_mps2).c_str() : "-",
                 r.spring_duration_s,
                 r.test_duration_s ? Format("%.3f", *r.test_duration_s).c_str() : "-");
  }
  md +=
      "\nAn impulse has no duration: the whole delta-V happens at t = 0, so its acceleration is a "
      "delta function and the impulse model can report neither a peak acceleration nor a contact "
      "time (`null` in its summary.json, `-` in `compare`). In the tests the target's delta-V "
      "builds up over the contact:";
  for (const studies::ImpulseComparisonRow& r : c.rows) {
    if (!r.test_delta_v_mps || !r.test_duration_s || !r.test_peak_ax_mps2) continue;
    md +=
        Format(" %s %.1f km/h over %.2f s (mean %.3f g against a peak of %.2f g);", r.id.c_str(),
               *r.test_delta_v_mps / kKph_mps, *r.test_duration_s,
               *r.test_delta_v_mps / *r.test_duration_s / kG_mps2, *r.test_peak_ax_mps2 / kG_mps2);
  }
  md +=
      " a peak and a duration are properties of that history, which the impulse replaces by its "
      "end state. At the paper's friction the impulse misses even the delta-V: the closing speed "
      "normal to the side is the approach speed times sin 15 deg, about a quarter of it, so the "
      "plastic normal impulse is small and a friction impulse mu times it stays small. Only the "
      "sticking ratio (the column above, three times the paper's mu) gives a delta-V near the "
      "spring model's and the test's: the end state of a contact that reaches a common velocity at "
      "the corner, which in the sideswipe friction builds up over a long slide, not an impact.\n\n";
  return md;
}

void AppendImpulseComparisonSection(const ReportInput& input, std::string& markdown) {
  const studies::ReproductionResults& results = input.studies();
  if (results.impulse) {
    markdown += ImpulseComparisonMarkdown(*results.impulse);
  } else {
    markdown +=
        "## Impulse-momentum model beside the spring model\n\n(not run: " + results.impulse_error +
        ")\n\n";
  }
}

}  // namespace sideswipe::report
