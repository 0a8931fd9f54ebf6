// "How the contact ends" report section (see contact_end_section.h).
#include "report/contact_end_section.h"

#include <algorithm>
#include <limits>
#include <map>

#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::Format;
using core::units::kKph_mps;

constexpr const char* kTitle = "## How the contact ends: the seven tests run to rest\n\n";

std::string Outcome(const studies::ContactEndRow& r) {
  if (r.separated) {
    std::string text =
        Format("separates at %.2f s (%s", r.separation_t_s, r.separation_reason.c_str());
    if (r.restitution) text += Format("; normal parting/approach speed %.2f", *r.restitution);
    return text + ")";
  }
  if (r.end_reason.starts_with("both vehicles at rest")) {
    return Format("stuck; at rest at %.2f s with %.0f N on the contact", r.end_time_s,
                  r.end_normal_force_N);
  }
  return Format("stuck at %.2f s (%s)", r.end_time_s, r.end_reason.c_str());
}

/// Smallest and largest of a column over the rows of one variant.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
};

}  // namespace

std::string ContactEndMarkdown(const studies::ContactEndStudy& study) {
  std::string md = kTitle;
  md += Format(
      "Every test run to rest (`solver.run_to_rest`, the coasting cars on the tires' rolling "
      "resistance, at most %.0f s in contact) under each variant of "
      "`studies/contact_end_study.h`, its parameters chosen once for all seven (docs/tires.md "
      "\"How the contact ends\" gives why). Observed: Table 3's contact time and delta-V; the "
      "paper saw the cars reach a common velocity and stick together in most tests, with little "
      "restitution, and the suspension's rebound separate them in some of the slowest "
      "(M2 and O2 are the candidates).\n\n",
      study.end_time_s);
  md +=
      "| test | observed dt s | observed dV km/h | variant | outcome | delta_t_s | time to "
      "common velocity s | target dV km/h |\n|---|---|---|---|---|---|---|---|\n";
  for (const studies::ContactEndRow& r : study.rows) {
    md += Format(
        "| %s | %s | %s | %s | %s | %.2f | %s | %.2f |\n", r.id.c_str(),
        r.measured_duration_s ? Format("%.2f", *r.measured_duration_s).c_str() : "-",
        r.measured_delta_v_mps ? Format("%.1f", *r.measured_delta_v_mps / kKph_mps).c_str() : "-",
        r.variant.c_str(), Outcome(r).c_str(), r.delta_t_s,
        r.reached_common_velocity ? Format("%.2f", r.time_to_common_velocity_s).c_str() : "never",
        r.target_delta_v_mps / kKph_mps);
  }
  // What the rows say, per variant.
  std::map<std::string, int> separated, tests;
  std::map<std::string, Range> dt, tcv;
  std::vector<std::string> order;
  Range observed;
  for (const studies::ContactEndRow& r : study.rows) {
    if (!tests.contains(r.variant)) order.push_back(r.variant);
    ++tests[r.variant];
    if (r.separated) ++separated[r.variant];
    dt[r.variant].Add(r.delta_t_s);
    if (r.reached_common_velocity) tcv[r.variant].Add(r.time_to_common_velocity_s);
    if (r.measured_duration_s) observed.Add(*r.measured_duration_s);
  }
  md += Format("\nTable 3's contact times lie in %.2f-%.2f s.", observed.lo, observed.hi);
  for (const std::string& v : order) {
    md += Format(" %s: %d of %d tests separate; delta_t_s %.2f-%.2f s", v.c_str(), separated[v],
                 tests[v], dt[v].lo, dt[v].hi);
    if (tcv.contains(v))
      md += Format(", time to common velocity %.2f-%.2f s", tcv[v].lo, tcv[v].hi);
    md += ".";
  }
  md +=
      " A stuck pair that decelerates together keeps the filtered a_x above 10 % of its peak, "
      "so delta_t_s then runs on to the stop; docs/tires.md says what the evidence points to.\n\n";
  return md;
}

void AppendContactEndSection(const ReportInput& input, std::string& markdown) {
  const studies::ReproductionResults& results = input.studies();
  if (results.contact_end) {
    markdown += ContactEndMarkdown(*results.contact_end);
  } else {
    markdown += std::string(kTitle) + "(not run: " + results.contact_end_error + ")\n\n";
  }
}

}  // namespace sideswipe::report
