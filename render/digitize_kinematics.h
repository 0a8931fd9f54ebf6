// Steps two and three of the digitiser (the paper's video analysis, closed on rendered frames):
// each vehicle's pose per frame from its two roof markers, whose midpoint is the CG and whose
// front-minus-rear direction is the heading; velocities by smoothed differencing (local quadratic
// fit, local_polynomial.h); and the comparison with a simulated trajectory. Image positions become
// metres with the camera scale; the overhead camera's columns run along inertial +x and its rows
// along +y (camera.h), so headings need no offset and positions one common translation, fitted as
// the mean difference over all frames of both vehicles.
#pragma once

#include <array>
#include <vector>

#include "core/trajectory.h"
#include "render/marker_finder.h"

namespace sideswipe::render {

struct DigitizeOptions {
  double scale_m_per_px = 0.006;          ///< Ground size of a pixel [m/px], > 0.
  double fps = 250.0;                     ///< Frame rate [1/s], > 0; frame k is at t = k / fps.
  double smoothing_half_window_s = 0.04;  ///< Half width of the differencing fit [s].
  int polynomial_order = 2;               ///< Order of the local fit [-].
  /// Throws core::InputError naming the option when a value is out of range.
  void Validate() const;
};

/// One vehicle's digitised track; arrays run over the frames.
struct DigitizedTrack {
  std::vector<bool> found;           ///< Both markers seen in the frame.
  std::vector<double> x_m;           ///< CG, image frame: column * scale [m].
  std::vector<double> y_m;           ///< CG, image frame: row * scale [m].
  std::vector<double> psi_rad;       ///< Heading (unwrapped), clockwise on screen [rad].
  std::vector<double> u_mps;         ///< Body forward velocity, smoothed differencing [m/s].
  std::vector<double> v_mps;         ///< Body lateral velocity (right +) [m/s].
  std::vector<bool> velocity_valid;  ///< Velocity computed (enough frames found nearby).
};

struct DigitizedRun {
  std::vector<double> t_s;  ///< Frame times [s].
  DigitizedTrack bullet;
  DigitizedTrack target;
};

/// Poses and velocities from per-frame markers (FindMarkers' order).
DigitizedRun DigitizeMarkers(const std::vector<std::array<MarkerObservation, 4>>& frames,
                             const DigitizeOptions& options);

/// Root-mean-square differences of one vehicle, digitised minus simulated.
struct TrackErrors {
  int frames = 0;                      ///< Frames compared.
  double position_rms_px = 0.0;        ///< CG position [px].
  double position_rms_m = 0.0;         ///< CG position [m].
  double heading_rms_deg = 0.0;        ///< Heading [deg].
  double forward_speed_rms_kph = 0.0;  ///< Body forward velocity u [km/h].
  double max_position_px = 0.0;        ///< Largest CG position difference [px].
};

struct DigitizeComparison {
  TrackErrors bullet;
  TrackErrors target;
  double offset_x_m = 0.0;  ///< Fitted inertial minus image-frame translation, x [m].
  double offset_y_m = 0.0;  ///< Same, y [m].
};

/// Compares `run` with `truth` (sampled linearly at the frame times; frames after its end are
/// skipped). Throws core::InputError when no frame can be compared.
DigitizeComparison CompareWithTrajectory(const DigitizedRun& run, const core::Trajectory& truth,
                                         const DigitizeOptions& options);

}  // namespace sideswipe::render
