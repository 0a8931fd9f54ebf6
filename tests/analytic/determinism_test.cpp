// Verifies determinism (issue "Hardening"): the same scene gives bit-identical trajectories on
// repeated runs, whether the trajectory storage is fresh or reused, for the spring and crush
// models.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "analytic/planar_model.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

/// True when every recorded number of the two runs has the same bits.
bool BitIdentical(const core::Trajectory& a, const core::Trajectory& b) {
  if (a.samples.size() != b.samples.size() || a.events.size() != b.events.size()) return false;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const core::Sample& x = a.samples[i];
    const core::Sample& y = b.samples[i];
    const double xs[] = {x.t_s,
                         x.bullet.x_m,
                         x.bullet.y_m,
                         x.bullet.psi_rad,
                         x.bullet.ax_mps2,
                         x.target.ax_mps2,
                         x.target.ay_mps2,
                         x.target.r_radps,
                         x.contact.normal_force_N,
                         x.contact.tangent_force_N,
                         x.contact.position_m};
    const double ys[] = {y.t_s,
                         y.bullet.x_m,
                         y.bullet.y_m,
                         y.bullet.psi_rad,
                         y.bullet.ax_mps2,
                         y.target.ax_mps2,
                         y.target.ay_mps2,
                         y.target.r_radps,
                         y.contact.normal_force_N,
                         y.contact.tangent_force_N,
                         y.contact.position_m};
    if (std::memcmp(xs, ys, sizeof xs) != 0) return false;
  }
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    if (std::memcmp(&a.events[i].t_s, &b.events[i].t_s, sizeof(double)) != 0) return false;
  }
  return std::memcmp(&a.key.max_position_m, &b.key.max_position_m, sizeof(double)) == 0;
}

TEST(Determinism, RepeatedRunsAreBitIdentical) {
  for (const std::string id : {"O6", "M6"}) {
    const core::Scenario sc = sideswipe::testing::LoadTest(id);
    const core::Trajectory first = SimulatePlanar(sc);
    const core::Trajectory second = SimulatePlanar(sc);
    EXPECT_TRUE(BitIdentical(first, second)) << id;
    // Reused storage (as the studies run it) changes nothing either.
    core::Trajectory reused = SimulatePlanar(sideswipe::testing::LoadTest("O2"));
    SimulatePlanarInto(sc, PlanarOptions{}, reused);
    EXPECT_TRUE(BitIdentical(first, reused)) << id;
  }
}

TEST(Determinism, CrushModelRepeatsBitIdentically) {
  const core::Scenario sc = sideswipe::testing::LoadTest("O3");
  PlanarOptions smac;
  smac.contact_model = ContactModel::kSmac;
  const core::Trajectory first = SimulatePlanar(sc, smac);
  const core::Trajectory second = SimulatePlanar(sc, smac);
  EXPECT_TRUE(BitIdentical(first, second));
}

}  // namespace
}  // namespace sideswipe::analytic
