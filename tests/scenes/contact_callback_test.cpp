// Verifies the contact callback (scenes/contact_callback.h): with the tire friction off, its
// forces conserve the total horizontal momentum of the two vehicles (equal and opposite forces);
// the force on the target acts at the corner's projection on its side (docs/model.md: the manifold
// point on the target, not the corner), read against the corner computed from the recorded poses;
// the contact height is the middle of the two boxes' common height range in rigid mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analytic/contact_geometry.h"
#include "analytic/impact_setup.h"
#include "core/scenario_loader.h"
#include "scenes/scene3d_model.h"
#include "scenes/scene_builder.h"

namespace sideswipe::scenes {
namespace {

const std::string kO3 = std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O3.toml";
const std::string kM4 = std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/M4.toml";
/// Relative drift of the total momentum allowed over the run (round-off of 10^4 steps) [-].
constexpr double kMomentumTolerance = 1e-9;
/// The recorded contact point and overlap agree with the corner geometry to this [m].
constexpr double kGeometryTolerance_m = 1e-3;

TEST(ContactCallbackTest, ForcesConserveMomentumWithTiresOff) {
  const core::Scenario s = core::LoadScenario(kO3, {"tires.mu=0"});
  Scene3d scene(s);
  auto momentum = [&]() {
    const btVector3 p = scene.bullet().body().getLinearVelocity() * s.bullet.mass_kg +
                        scene.target().body().getLinearVelocity() * s.target.mass_kg;
    return btVector3(p.x(), 0.0, p.z());  // horizontal
  };
  const btVector3 p0 = momentum();
  double largest_force_N = 0.0;
  for (int i = 0; i < 4000; ++i) {
    scene.world().Step();
    largest_force_N = std::max(
        largest_force_N, static_cast<double>(scene.contact().last_force_on_target_N().length()));
    EXPECT_LT((momentum() - p0).length(), kMomentumTolerance * p0.length()) << "step " << i;
  }
  EXPECT_GT(largest_force_N, 1000.0);  // the contact did push
}

void ExpectContactAtCornerProjection(const std::string& scene_file) {
  const core::Scenario s = core::LoadScenario(scene_file);
  const analytic::ImpactSetup setup = analytic::PlaceVehicles(s);
  const core::Trajectory t = SimulateScene3d(s);
  int checked = 0;
  for (const core::Sample& sample : t.samples) {
    if (sample.contact.state == core::ContactState::kOpen || sample.t_s > 1.5) continue;
    const auto body = [](const core::VehicleSample& v) {
      return analytic::PlanarBodyState{v.x_m, v.y_m, v.psi_rad, v.u_mps, v.v_mps, v.r_radps};
    };
    const analytic::ContactKinematics kin = analytic::ComputeContactKinematics(
        setup.geometry, body(sample.bullet), body(sample.target));
    EXPECT_NEAR(sample.contact.position_m, kin.p_x_m, kGeometryTolerance_m) << sample.t_s;
    EXPECT_NEAR(sample.contact.overlap_m, kin.overlap_m, kGeometryTolerance_m) << sample.t_s;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(ContactCallbackTest, TargetForceActsAtTheCornersProjection) {
  ExpectContactAtCornerProjection(kO3);
}

TEST(ContactCallbackTest, ExtendedCornerOfTheMSeriesIsTheContact) {
  ExpectContactAtCornerProjection(kM4);
}

TEST(ContactCallbackTest, ContactHeightIsTheMiddleOfTheCommonHeightRange) {
  const core::Scenario s = core::LoadScenario(kO3);
  const core::Trajectory t = SimulateScene3d(s);
  const double lo = std::max(s.bullet.ground_clearance_m, s.target.ground_clearance_m);
  const double hi = std::min(s.bullet.ground_clearance_m + s.bullet.body_height_m,
                             s.target.ground_clearance_m + s.target.body_height_m);
  int checked = 0;
  for (const core::Sample& sample : t.samples) {
    if (sample.contact.state == core::ContactState::kOpen || sample.t_s > 1.0) continue;
    EXPECT_NEAR(sample.contact.height_m, 0.5 * (lo + hi), 0.005) << sample.t_s;
    ++checked;
  }
  // The contact is active for most of the first second on O3 (common velocity near 0.72 s).
  EXPECT_GT(checked, 500);
}

}  // namespace
}  // namespace sideswipe::scenes
