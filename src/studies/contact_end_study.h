// How the contact ends (issue 23 item 3; docs/tires.md "How the contact ends"): the seven staged
// tests run to rest under the rig's tire and compliance variants, with their parameters chosen once
// for all seven, against what the paper saw (Table 3's contact time and delta-V; the cars stuck
// together in most tests and separated on the suspension's rebound in some of the slowest). Each
// run: whether the cars separate and when, how the run ends and the force left on the contact,
// the normal separation speed over the normal approach speed, delta_t_s, the time to common
// velocity and the target's delta-V.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::studies {

/// One variant: what it changes on a staged test (beyond the run to rest every variant has).
struct ContactEndVariant {
  std::string label;                       ///< As the table shows it.
  bool brush = false;                      ///< tires.model = "brush" (docs/tires.md).
  double contact_damping_N_s_per_m = 0.0;  ///< effects.contact_damping (0: off).
  double sprung_frequency_hz = 0.0;        ///< effects.sprung_frequency (0: off).
  double sprung_damping_ratio = 0.0;       ///< effects.sprung_damping_ratio.
  bool body_roll = false;                  ///< effects.body_roll.
};

/// The variants of the study (docs/tires.md gives why each value).
std::vector<ContactEndVariant> ContactEndVariants();

struct ContactEndRow {
  std::string id;                              ///< Test.
  std::string variant;                         ///< ContactEndVariant::label.
  std::optional<double> measured_duration_s;   ///< Table 3's contact time [s].
  std::optional<double> measured_delta_v_mps;  ///< Table 3's target delta-V [m/s].
  bool separated = false;                      ///< The contact ended within the run.
  double separation_t_s = 0.0;                 ///< When [s] (separated).
  std::string separation_reason;    ///< "overlap closed" or "corner passed the side's end".
  std::string end_reason;           ///< Why the run ended.
  double end_time_s = 0.0;          ///< When [s].
  double end_normal_force_N = 0.0;  ///< Force left on the contact at the end [N].
  /// Normal separation speed over normal approach speed (the overlap rate at separation over its
  /// value at first contact), when the overlap closed [-].
  std::optional<double> restitution;
  double delta_t_s = 0.0;                  ///< contact.delta_t_s [s].
  double time_to_common_velocity_s = 0.0;  ///< [s] (the run's end when never reached).
  bool reached_common_velocity = false;
  double target_delta_v_mps = 0.0;  ///< [m/s].
};

struct ContactEndStudy {
  std::vector<ContactEndRow> rows;  ///< Test by test, each in ContactEndVariants() order.
  double end_time_s = 0.0;          ///< The longest contact phase each run was given [s].
};

/// Runs every test of `tests` under every variant (spring model, run to rest, every sample kept).
ContactEndStudy RunContactEndStudy(const std::vector<core::Scenario>& tests);

}  // namespace sideswipe::studies
