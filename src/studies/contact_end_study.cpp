// How the contact ends (see contact_end_study.h).
#include "studies/contact_end_study.h"

#include <cmath>

#include "core/trajectory_summary.h"
#include "models/model_run.h"

namespace sideswipe::studies {
namespace {

/// The contact phase every run is given before it must have separated [s]: the slowest test stays
/// stuck and creeping for about 6 s (docs/tires.md).
constexpr double kContactPhase_s = 20.0;

}  // namespace

std::vector<ContactEndVariant> ContactEndVariants() {
  // Contact damping of 8 kN s/m is about critical for the 125 lbf/in spring against the pair's
  // effective mass of 700 kg (2 sqrt(k m) = 7.8 kN s/m); the body on its wheels at 1.5 Hz and a
  // damping ratio of 0.5 is a passenger car's lateral give with firm damping (docs/tires.md).
  return {{.label = "coulomb"},
          {.label = "coulomb + body roll", .body_roll = true},
          {.label = "brush", .brush = true},
          {.label = "brush + contact damping 8 kN s/m",
           .brush = true,
           .contact_damping_N_s_per_m = 8000.0},
          {.label = "brush + body on wheels 1.5 Hz, zeta 0.5",
           .brush = true,
           .sprung_frequency_hz = 1.5,
           .sprung_damping_ratio = 0.5}};
}

ContactEndStudy RunContactEndStudy(const std::vector<core::Scenario>& tests) {
  ContactEndStudy study;
  study.end_time_s = kContactPhase_s;
  core::Trajectory t;
  for (const core::Scenario& test : tests) {
    for (const ContactEndVariant& v : ContactEndVariants()) {
      core::Scenario s = test;
      s.solver.run_to_rest = true;
      s.solver.end_time_s = kContactPhase_s;
      s.tires.model = v.brush ? core::TireParams::Model::kBrush : core::TireParams::Model::kCoulomb;
      s.effects.contact_damping_N_s_per_m = v.contact_damping_N_s_per_m;
      s.effects.sprung_frequency_hz = v.sprung_frequency_hz;
      if (v.sprung_frequency_hz > 0.0) s.effects.sprung_damping_ratio = v.sprung_damping_ratio;
      s.effects.body_roll = v.body_roll;
      models::Run(s, models::ModelKind::kSpring, t);
      const core::Summary sum = core::Summarize(t, s);
      ContactEndRow row;
      row.id = test.id;
      row.variant = v.label;
      row.measured_duration_s = test.measured.duration_s;
      row.measured_delta_v_mps = test.measured.delta_v_mps;
      row.separated = t.key.separated;
      row.separation_t_s = t.key.separation_t_s;
      row.separation_reason = t.key.separation_reason;
      row.end_reason = sum.end_reason;
      row.end_time_s = sum.end_time_s;
      row.end_normal_force_N = sum.contact.end_normal_force_N;
      row.delta_t_s = sum.contact.delta_t_s;
      row.reached_common_velocity = sum.contact.reached_common_velocity;
      row.time_to_common_velocity_s = sum.contact.time_to_common_velocity_s;
      row.target_delta_v_mps = sum.target.delta_v_mps;
      if (t.key.separated && t.key.separation_reason == "overlap closed" && t.samples.size() > 2) {
        // The overlap rate from the samples: first contact, and the last interval in contact.
        const double dt_s = 1.0 / t.sample_hz;
        const double approach_mps =
            (t.samples[1].contact.overlap_m - t.samples[0].contact.overlap_m) / dt_s;
        const auto last = static_cast<std::size_t>(t.key.separation_t_s * t.sample_hz);
        if (last >= 1 && last < t.samples.size() && approach_mps > 0.0) {
          const double parting_mps =
              (t.samples[last - 1].contact.overlap_m - t.samples[last].contact.overlap_m) / dt_s;
          row.restitution = parting_mps / approach_mps;
        }
      }
      study.rows.push_back(row);
    }
  }
  return study;
}

}  // namespace sideswipe::studies
