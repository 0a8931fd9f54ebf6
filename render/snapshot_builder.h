// Frame snapshots of a recorded run: the poses, dimensions and contact of a core::Trajectory at any
// time, linearly interpolated between samples, with the damage trace left so far on the target's
// struck side (the contact positions s(t) seen up to that time, docs/model.md "Contact"). It needs
// only core types, so any model's trajectory renders the same way; the struck side comes from the
// scenario's impact configuration. When the run carries a crush profile of the target (crush model,
// the profile at the run's end), each frame shows it scaled by the crush reached so far (the
// samples' largest crush over its final value), the deformed edge being each outline point moved
// toward the CG along its ray by the crush.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "render/frame_snapshot.h"

namespace sideswipe::render {

/// How snapshots look beyond what the run fixes.
struct SnapshotOptions {
  std::string title;               ///< HUD title; empty: "<scene id> <model>".
  Rgb8 bullet_color{40, 95, 190};  ///< Bullet paint (blue).
  Rgb8 target_color{190, 60, 45};  ///< Target paint (red).
  /// Distance between a vehicle's two roof markers along its centreline [m], centred on the CG.
  double marker_spacing_m = 0.8;
  double marker_radius_m = 0.08;  ///< Roof marker radius [m].
  /// A new damage-trace point is kept when s moved at least this far from the last one [m].
  double trace_step_m = 0.002;
};

/// Builds snapshots of one run. Keeps copies of what it needs, so the inputs may go away.
class SnapshotBuilder {
 public:
  /// Throws core::InputError when the trajectory has no samples.
  SnapshotBuilder(const core::Scenario& scenario, const core::Trajectory& trajectory,
                  const SnapshotOptions& options = {});

  /// The run at time `t_s` (clamped to [StartTime_s(), EndTime_s()]).
  FrameSnapshot At(double t_s) const;
  /// Time of the last sample [s].
  double EndTime_s() const;
  /// Time of the first sample [s]: 0, or the start of the approach (t < 0; docs/model.md "The
  /// approach"), which is drawn like the rest of the run.
  double StartTime_s() const;
  /// Time of the largest contact force magnitude |(F_n, F_t)| up to `until_s` [s] (0 when the run
  /// has none).
  double PeakContactForceTime_s(double until_s = 1e300) const;

 private:
  struct TracePoint {
    double t_s;         ///< Time the point was reached [s].
    double position_m;  ///< Contact position s along the side [m].
  };

  core::Trajectory trajectory_;
  std::vector<double> target_ax_filtered_mps2_;  ///< Target a_x, zero-phase low-pass [m/s^2].
  std::vector<double> bullet_ax_filtered_mps2_;  ///< Bullet a_x, same filter [m/s^2].
  std::vector<TracePoint> trace_;
  /// Final crush profile of the target: undamaged outline points and inward crush vectors [m].
  std::vector<std::pair<Point2, Point2>> crush_outline_and_depth_target_m_;
  double final_max_crush_m_ = 0.0;  ///< Largest crush of the profile [m].
  VehicleSnapshot bullet_template_;
  VehicleSnapshot target_template_;
  double side_y_m_ = 0.0;         ///< Target-frame y of the struck side [m].
  double inward_normal_y_ = 1.0;  ///< Target-frame y of the side's inward normal [-].
  std::string title_;
  std::string model_;
  RoadSnapshot road_;
  double contact_height_m_ = 0.0;  ///< Mean contact height over the contact (0: not known) [m].
  bool has_roll_ = false;          ///< Some sample has a nonzero roll of either vehicle.
};

}  // namespace sideswipe::render
