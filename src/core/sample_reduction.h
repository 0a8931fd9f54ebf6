// The reduction of a run's samples that the summary needs (docs/model.md "Summary"), kept while
// the run goes so that a study run can skip storing its samples (core::Recording::kSummary):
// per vehicle the raw and signed peaks, the inertial velocity at t = 0 and the largest and last
// |V(t) - V(0)|, the last pose; for the contact the largest crush and (while in contact) trace
// drop; and the four accelerations a_x, a_y of bullet and target on the sample grid, after the
// 0.1 s of zeros the filter needs in front (trajectory_summary.cpp filters them at the end: the
// backward pass of filtfilt needs the whole forward-filtered signal, so only these 32 bytes a
// sample are stored instead of the whole 320-byte sample).
//
// Summarize builds the same reduction from stored samples, one Add per sample, so a summary from
// a run without samples equals the one from its samples bit for bit.
#pragma once

#include <cstddef>
#include <vector>

namespace sideswipe::core {

struct Sample;
struct VehicleSample;

/// What the summary reads of one vehicle's samples.
struct VehicleReduction {
  double peak_ax_raw_mps2 = 0.0;          ///< Raw a_x, signed sample of largest magnitude [m/s^2].
  double max_ay_raw_mps2 = 0.0;           ///< Largest raw a_y, 0 when none is positive [m/s^2].
  double min_ay_raw_mps2 = 0.0;           ///< Smallest raw a_y, 0 when none is negative [m/s^2].
  double peak_yaw_rate_radps = 0.0;       ///< Yaw rate, signed sample of largest magnitude [rad/s].
  double peak_roll_rad = 0.0;             ///< Body roll, signed sample of largest magnitude [rad].
  double v0_x_mps = 0.0, v0_y_mps = 0.0;  ///< Inertial CG velocity of the first sample [m/s].
  double delta_v_peak_mps = 0.0;          ///< Largest |V - V0| [m/s].
  double delta_v_end_mps = 0.0;           ///< |V - V0| of the last sample [m/s].
  /// Pose and body velocity of the last sample [m, m, rad, m/s, m/s].
  double last_x_m = 0.0, last_y_m = 0.0, last_psi_rad = 0.0, last_u_mps = 0.0, last_v_mps = 0.0;
};

/// The running reduction of the samples of one run (see the top of this file).
class SampleReduction {
 public:
  /// Lanes of `accelerations()`: bullet a_x, a_y, target a_x, a_y.
  static constexpr std::size_t kLanes = 4;
  /// Zero acceleration in front of t = 0 for the filter [s] (the cars coast before contact).
  static constexpr double kPreContactPad_s = 0.1;

  /// Empties the reduction for samples at `sample_hz` [Hz], with room for `expected_samples`
  /// (storage kept for the next run).
  void Reset(double sample_hz, std::size_t expected_samples = 0);
  /// Empties it and marks it unused (a run that keeps samples, or none at all).
  void Clear();
  /// Adds the next sample (uniform in time from t = 0).
  void Add(const Sample& sample);

  /// Samples added since Reset.
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  /// Rate given to Reset [Hz].
  double sample_hz() const { return sample_hz_; }
  /// Time of the last sample added [s].
  double last_t_s() const { return last_t_s_; }
  const VehicleReduction& bullet() const { return vehicle_[0]; }
  const VehicleReduction& target() const { return vehicle_[1]; }
  /// Largest permanent crush over the samples (crush model) [m].
  double max_crush_m() const { return max_crush_m_; }
  /// Largest trace drop over the samples in contact (body roll) [m].
  double trace_drop_m() const { return trace_drop_m_; }
  /// Leading zero samples of `accelerations()` (kPreContactPad_s at the sample rate).
  std::size_t pad() const { return pad_; }
  /// The accelerations, interleaved (sample i of lane j at (pad + i) * kLanes + j) [m/s^2].
  const std::vector<double>& accelerations() const { return accelerations_; }

 private:
  /// cos and sin of the heading of the previous sample of one vehicle, and how many samples ago
  /// they came from the library functions.
  struct HeadingTrig {
    double psi_rad = 0.0, cos_psi = 1.0, sin_psi = 0.0;
    int age = -1;  ///< -1: none yet.
  };
  void AddVehicle(const VehicleSample& s, VehicleReduction& r, HeadingTrig& trig);

  double sample_hz_ = 0.0;
  std::size_t count_ = 0;
  std::size_t pad_ = 0;
  double last_t_s_ = 0.0;
  VehicleReduction vehicle_[2];
  HeadingTrig trig_[2];
  double max_crush_m_ = 0.0;
  double trace_drop_m_ = 0.0;
  std::vector<double> accelerations_;
};

}  // namespace sideswipe::core
