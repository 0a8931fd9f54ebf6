// Synthetic measured scalars: see series_synthetic.h.
#include "diagnose/series_synthetic.h"

#include <random>
#include <vector>

#include "core/units.h"
#include "diagnose/scalar_case.h"

namespace sideswipe::diagnose {

core::Scenario WithSyntheticScalars(const core::Scenario& nominal, const core::Scenario& truth,
                                    std::uint64_t seed, double noise_scale) {
  core::Scenario probe = truth;
  core::MeasuredValues& pm = probe.measured;
  pm = nominal.measured;
  // Every Table 3 quantity, so that MeasuredScalars lists them (values replaced below).
  pm.peak_ax_g = 0.0;
  pm.peak_ay_g = 0.0;
  pm.delta_v_mps = 0.0;
  pm.duration_s = 0.0;
  pm.damage_length_m = 0.0;
  pm.bullet_fx_N.reset();
  pm.bullet_fy_N.reset();
  pm.target_fx_N.reset();
  pm.target_fy_N.reset();
  pm.crush_depth_m.reset();
  const std::vector<ScalarQuantity> q = MeasuredScalars(probe);
  core::Trajectory scratch;
  const std::vector<double> v = ModelScalars(probe, q, scratch);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  core::Scenario out = nominal;
  core::MeasuredValues& m = out.measured;
  m = pm;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const double value = v[j] + noise_scale * q[j].uncertainty * unit(rng);
    if (q[j].name == "peak_ax") m.peak_ax_g = value / core::units::kG_mps2;
    if (q[j].name == "peak_ay") m.peak_ay_g = value / core::units::kG_mps2;
    if (q[j].name == "delta_v") m.delta_v_mps = value;
    if (q[j].name == "duration") m.duration_s = value;
    if (q[j].name == "damage_length") m.damage_length_m = value;
  }
  return out;
}

}  // namespace sideswipe::diagnose
