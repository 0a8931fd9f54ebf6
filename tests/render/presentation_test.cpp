// Presentation-view tests: the body pose rolls the right side down by width * sin(roll); a vehicle
// mesh spans its vehicle's length, width and height; Lambert shading gives the ambient share in
// shadow and the full share facing the sun; the follow camera keeps the vehicles' midpoint at the
// image centre; a still of O3 at peak force shows both paints, the road, the arrow and a caption
// whose speeds are the run's; the damage inset shows the scrape the striking car hides, its length
// the trace's; the roll inset appears only for a run that records roll.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic/planar_model.h"
#include "core/units.h"
#include "render/caption_overlay.h"
#include "render/follow_camera.h"
#include "render/lit_mesh.h"
#include "render/presentation_geometry.h"
#include "render/presentation_insets.h"
#include "render/run_media.h"
#include "render/snapshot_builder.h"
#include "render/vehicle_mesh.h"
#include "tests/render/pixel_count.h"
#include "tests/render/synthetic_motion.h"

namespace sideswipe::render {
namespace {

/// Float vertices: positions agree with double arithmetic to about 1e-6 m.
constexpr double kFloatRoundOff_m = 1e-5;

class PresentationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new core::Scenario(testing::LoadTest("O3"));
    trajectory_ = new core::Trajectory(analytic::SimulatePlanar(*scenario_));
  }
  static void TearDownTestSuite() {
    delete scenario_;
    delete trajectory_;
  }
  static core::Scenario* scenario_;
  static core::Trajectory* trajectory_;
};
core::Scenario* PresentationTest::scenario_ = nullptr;
core::Trajectory* PresentationTest::trajectory_ = nullptr;

TEST_F(PresentationTest, RollPutsTheRightSideDownByWidthTimesSinRoll) {
  VehicleSnapshot v = SnapshotBuilder(*scenario_, *trajectory_).At(0.0).target;
  v.roll_rad = 5.0 * M_PI / 180.0;
  const BodyPose pose(v, true);
  const double h = v.cg_height_m;
  // Inertial z is down: the right side's point has the larger z.
  const double drop_m = pose.At(0, 0.5 * v.width_m, h).z() - pose.At(0, -0.5 * v.width_m, h).z();
  EXPECT_NEAR(drop_m, v.width_m * std::sin(v.roll_rad), 1e-12);
  // Pitch nose up lifts the front bumper by its distance from the CG times sin(pitch).
  v.roll_rad = 0.0;
  v.pitch_rad = 2.0 * M_PI / 180.0;
  const BodyPose pitched(v, true);
  EXPECT_NEAR(-(pitched.At(v.front_x_m, 0, h).z() + h), v.front_x_m * std::sin(v.pitch_rad), 1e-12);
}

TEST_F(PresentationTest, AVehicleMeshSpansTheVehiclesLengthWidthAndHeight) {
  VehicleSnapshot v = SnapshotBuilder(*scenario_, *trajectory_).At(0.0).bullet;
  v.x_m = v.y_m = v.psi_rad = 0.0;  // body frame = inertial frame
  TriangleBatch batch;
  const Lighting lighting;
  LitMesh mesh(batch, lighting);
  AddVehicleMesh(v, VehicleLook{}, mesh);
  double min_x = 1e9, max_x = -1e9, max_y = 0.0, max_h = 0.0, min_h = 1e9;
  for (const Vertex& p : batch.vertices()) {
    min_x = std::min<double>(min_x, p.x);
    max_x = std::max<double>(max_x, p.x);
    max_y = std::max<double>(max_y, std::abs(p.y));
    max_h = std::max<double>(max_h, -p.z);
    min_h = std::min<double>(min_h, -p.z);
  }
  // Lamps and seams stand 4-6 mm off the faces they sit on (vehicle_mesh.cpp kDetailOffset_m).
  constexpr double kDetail_m = 0.0065;
  EXPECT_NEAR(max_x, v.front_x_m, kDetail_m);
  EXPECT_NEAR(min_x, v.rear_x_m, kDetail_m);
  EXPECT_NEAR(max_y, 0.5 * v.width_m, kDetail_m);
  EXPECT_NEAR(max_h, v.height_m, kFloatRoundOff_m);
  EXPECT_NEAR(min_h, 0.0, kFloatRoundOff_m);  // the tires stand on the ground
}

TEST(LitMeshTest, LambertGivesTheAmbientShareInShadowAndTheFullShareFacingTheSun) {
  const Lighting lighting;
  const Rgb8 paint{200, 100, 50};
  const Rgb8 lit = LitColor(paint, lighting.to_sun_inertial, lighting);
  const Rgb8 dark = LitColor(paint, -lighting.to_sun_inertial, lighting);
  const double full = lighting.ambient + lighting.diffuse;
  // One 8-bit step of rounding.
  EXPECT_NEAR(lit.g, std::min(255.0, 100 * full), 0.5);
  EXPECT_NEAR(lit.b, 50 * full, 0.5);
  EXPECT_NEAR(dark.r, 200 * lighting.ambient, 0.5);
  EXPECT_NEAR(dark.b, 50 * lighting.ambient, 0.5);
}

TEST_F(PresentationTest, TheFollowCameraKeepsTheVehiclesMidpointAtTheImageCentre) {
  const SnapshotBuilder builder(*scenario_, *trajectory_);
  FollowCameraOptions options;
  options.smoothing_s = 1e-3;  // no smoothing: the focus is the midpoint itself
  options.focus_height_m = 0.0;
  const FollowCamera camera(builder, builder.EndTime_s(), options);
  for (double t_s : {0.0, 0.5, 1.2}) {
    const FrameSnapshot f = builder.At(t_s);
    const Camera c = camera.At(t_s, 640, 360);
    const Eigen::Vector2d px = c.ProjectToPixel(
        {0.5 * (f.bullet.x_m + f.target.x_m), 0.5 * (f.bullet.y_m + f.target.y_m), 0.0});
    // The track is sampled every 20 ms and interpolated linearly: well under a pixel here.
    EXPECT_NEAR(px.x(), 320.0, 0.5) << t_s;
    EXPECT_NEAR(px.y(), 180.0, 0.5) << t_s;
  }
}

using testing::CountNear;

TEST_F(PresentationTest, AStillAtPeakForceShowsBothBodiesTheRoadTheArrowAndTheCaption) {
  const double t_s = PosterTime_s(*scenario_, *trajectory_);
  StillOptions options;
  options.width_px = 640;
  options.height_px = 360;
  const Image image = RenderStill(*scenario_, *trajectory_, t_s, options);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 360);
  // A roof faces the sun about as much as the light allows: paint times ambient + diffuse * cos.
  const PresentationStyle style;
  const Eigen::Vector3d up(0, 0, -1);
  const SnapshotOptions paint;
  constexpr int kMinRoofPixels = 300, kTolerance = 3;
  EXPECT_GT(CountNear(image, LitColor(paint.bullet_color, up, style.lighting), kTolerance),
            kMinRoofPixels);
  EXPECT_GT(CountNear(image, LitColor(paint.target_color, up, style.lighting), kTolerance),
            kMinRoofPixels);
  EXPECT_GT(CountNear(image, style.asphalt, kTolerance), 20000);                  // the road
  EXPECT_GT(CountNear(image, style.lane_paint, kTolerance), 200);                 // its markings
  EXPECT_GT(CountNear(image, LitColor(style.arrow, up, style.lighting), 6), 20);  // the arrow
  // The caption's speeds are the run's at that time, in km/h.
  const FrameSnapshot f = SnapshotBuilder(*scenario_, *trajectory_).At(t_s);
  const std::vector<std::string> lines = CaptionLines(f, style);
  char expected[64];
  std::snprintf(expected, sizeof expected, "BULLET %.1f KM/H",
                f.bullet.speed_mps / core::units::kKph_mps);
  EXPECT_NE(lines[0].find(expected), std::string::npos) << lines[0];
  EXPECT_GT(f.bullet.speed_mps, 0.5);  // O3's bullet is still moving at peak force
}

/// Pixels of `image` inside `rect` within `tolerance` of `color` in every channel.
int CountNearIn(const Image& image, const PanelRect& rect, Rgb8 color, int tolerance) {
  int n = 0;
  for (int row = rect.top_px; row < rect.top_px + rect.height_px; ++row) {
    for (int col = rect.left_px; col < rect.left_px + rect.width_px; ++col) {
      const Rgb8 p = image.At(col, row);
      if (std::abs(p.r - color.r) <= tolerance && std::abs(p.g - color.g) <= tolerance &&
          std::abs(p.b - color.b) <= tolerance) {
        ++n;
      }
    }
  }
  return n;
}

TEST_F(PresentationTest, TheDamageInsetShowsTheScrapeTheStrikingCarHides) {
  const double t_s = PosterTime_s(*scenario_, *trajectory_);
  const FrameSnapshot f = SnapshotBuilder(*scenario_, *trajectory_).At(t_s);
  StillOptions options;
  options.width_px = 960;
  options.height_px = 540;
  const PresentationStyle& style = options.renderer.presentation;
  const std::vector<Inset> insets =
      PresentationInsets(f, options.width_px, options.height_px, style.insets);
  ASSERT_EQ(insets.size(), 1u);  // the planar run records no roll: no view from behind
  const Inset& inset = insets[0];
  // The scrape's face: the target's struck side, lit by the sun.
  const double side = f.road.struck_side_sign;
  const Rgb8 scrape =
      LitColor(style.trace, BodyPose(f.target, true).Direction(0, side, 0), style.lighting);
  // Its expected area in the inset: the trace length times the band's height, at the inset's
  // scale at the side (a telephoto view square to the side: the scale varies by a few percent).
  const double length_m = DamageTraceLength_m(f);
  ASSERT_GT(length_m, 0.5);  // O3's bullet has slid along the side by its peak force
  const BodyPose pose(f.target, false);
  const Eigen::Vector2d p0 = inset.camera.ProjectToPixel(pose.At(0.0, side * 0.5, 0.5));
  const Eigen::Vector2d p1 = inset.camera.ProjectToPixel(pose.At(1.0, side * 0.5, 0.5));
  const double px_per_m = (p1 - p0).norm();
  const double expected_px = length_m * 2.0 * style.trace_half_height_m * px_per_m * px_per_m;
  const Image with = RenderStill(*scenario_, *trajectory_, t_s, options);
  // Edge pixels blend with the body; at least half the band is the scrape's own colour.
  constexpr int kTolerance = 4;
  const int in_inset = CountNearIn(with, inset.rect, scrape, kTolerance);
  EXPECT_GT(in_inset, 0.5 * expected_px) << expected_px;
  EXPECT_LT(in_inset, 1.5 * expected_px) << expected_px;
  // Without the inset the same place shows the main view, where the bullet covers the scrape.
  options.renderer.presentation.insets.damage = false;
  const Image without = RenderStill(*scenario_, *trajectory_, t_s, options);
  EXPECT_LT(CountNearIn(without, inset.rect, scrape, kTolerance), 0.05 * expected_px);
}

TEST_F(PresentationTest, TheRollInsetAppearsOnlyForARunThatRecordsRoll) {
  FrameSnapshot f = SnapshotBuilder(*scenario_, *trajectory_).At(1.0);
  EXPECT_FALSE(f.run_has_roll);  // the planar spring model keeps both bodies flat
  const InsetStyle style;
  EXPECT_EQ(PresentationInsets(f, 1920, 1080, style).size(), 1u);
  f.run_has_roll = true;
  f.target.roll_rad = 4.5 * M_PI / 180.0;
  const std::vector<Inset> insets = PresentationInsets(f, 1920, 1080, style);
  ASSERT_EQ(insets.size(), 2u);
  EXPECT_EQ(insets[1].kind, InsetKind::kRoll);
  EXPECT_NE(InsetTitle(f, InsetKind::kRoll).find("TARGET +4.5 DEG"), std::string::npos);
  // Too narrow a panel (one of two side by side at 640 px) has none.
  EXPECT_TRUE(PresentationInsets(f, 320, 360, style).empty());
}

}  // namespace
}  // namespace sideswipe::render
