// Renderer tests on small frames: a vehicle at a known pose puts its roof markers on the pixels the
// camera predicts; a frame of O3 shows both vehicles and all four markers; the same run renders
// bit-identical frames twice; overhead columns and rows follow inertial x and y.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/planar_model.h"
#include "render/camera.h"
#include "render/frame_renderer.h"
#include "render/marker_finder.h"
#include "render/snapshot_builder.h"
#include "tests/render/pixel_count.h"
#include "tests/render/synthetic_motion.h"

namespace sideswipe::render {
namespace {

/// The bound: a marker centroid within one pixel of where the camera puts it.
constexpr double kMarkerTolerance_px = 1.0;

/// A frame of two vehicles standing at the given poses (no contact).
FrameSnapshot StandingFrame(double target_x_m, double target_y_m, double target_psi_rad,
                            double bullet_psi_rad) {
  const core::Scenario scenario = testing::LoadTest("O3");
  testing::BodyMotion still_bullet{-1.5,
                                   -2.6,
                                   bullet_psi_rad,
                                   [](double) { return 0.0; },
                                   [](double) { return 0.0; },
                                   [](double) { return 0.0; }};
  testing::BodyMotion still_target{target_x_m,
                                   target_y_m,
                                   target_psi_rad,
                                   [](double) { return 0.0; },
                                   [](double) { return 0.0; },
                                   [](double) { return 0.0; }};
  const core::Trajectory trajectory = testing::IntegrateMotion(still_bullet, still_target, 0.01);
  return SnapshotBuilder(scenario, trajectory).At(0.0);
}

Eigen::Vector3d MarkerWorld(const VehicleSnapshot& v, int i) {
  const double c = std::cos(v.psi_rad), s = std::sin(v.psi_rad);
  const Point2& m = v.markers_body_m[i];
  return {v.x_m + c * m.x - s * m.y, v.y_m + s * m.x + c * m.y, -v.height_m};
}

TEST(RenderTest, MarkersOfAVehicleAtAKnownPoseLandOnThePredictedPixels) {
  FrameRenderer renderer(480, 270);
  const double scale_m_per_px = 0.025;
  for (const double psi_deg : {0.0, 17.0, -38.0, 90.0, 145.0}) {
    const FrameSnapshot frame = StandingFrame(0.37, 0.21, psi_deg * M_PI / 180.0, 0.26);
    Panel panel;
    panel.camera = OverheadCamera(-0.5, -1.0, scale_m_per_px, 480, 270);
    panel.frame = frame;
    const Image image = renderer.Render({panel});
    const auto markers = FindMarkers(image, RendererMarkerColors());
    const VehicleSnapshot* vehicles[4] = {&frame.bullet, &frame.bullet, &frame.target,
                                          &frame.target};
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(markers[k].found) << "marker " << k << " at " << psi_deg << " deg";
      const Eigen::Vector2d expected =
          panel.camera.ProjectToPixel(MarkerWorld(*vehicles[k], k % 2));
      EXPECT_NEAR(markers[k].column_px, expected.x(), kMarkerTolerance_px) << k << " " << psi_deg;
      EXPECT_NEAR(markers[k].row_px, expected.y(), kMarkerTolerance_px) << k << " " << psi_deg;
    }
  }
}

TEST(RenderTest, TheApproachIsDrawnFromTheStartOfTheRunOnTheRoadOfFirstContact) {
  // O3 started 0.5 s before first contact: the frames begin at -0.5 s with the bullet where the
  // approach puts it, and the road still lies along the target at t = 0.
  const core::Scenario s = testing::LoadTest("O3", {"solver.start_before_contact_s=0.5"});
  core::Trajectory run = analytic::SimulatePlanar(s);
  core::Trajectory with = run;
  core::Sample before = run.samples.front();
  before.t_s = -0.5;
  before.bullet.x_m -= 1.0;
  before.target.x_m -= 2.0;  // so a road taken from the first sample would lie elsewhere
  with.approach = {before};
  const SnapshotBuilder builder(s, with);
  EXPECT_DOUBLE_EQ(builder.StartTime_s(), -0.5);
  EXPECT_DOUBLE_EQ(builder.At(-0.5).bullet.x_m, before.bullet.x_m);
  EXPECT_DOUBLE_EQ(builder.At(-1.0).bullet.x_m, before.bullet.x_m);  // clamped to the start
  EXPECT_DOUBLE_EQ(builder.At(0.0).bullet.x_m, run.samples.front().bullet.x_m);
  const FrameSnapshot without = SnapshotBuilder(s, run).At(0.0);
  EXPECT_EQ(builder.At(0.0).road.origin_m.x, without.road.origin_m.x);
  EXPECT_EQ(builder.At(0.0).road.heading_rad, without.road.heading_rad);
}

TEST(RenderTest, OverheadColumnsFollowInertialXAndRowsInertialY) {
  // Clockwise-positive heading must turn clockwise on screen: +x is right, +y is down.
  const Camera camera = OverheadCamera(0.0, 0.0, 0.01, 200, 100);
  const Eigen::Vector2d origin = camera.ProjectToPixel({0.0, 0.0, 0.0});
  const Eigen::Vector2d plus_x = camera.ProjectToPixel({0.1, 0.0, -1.0});
  const Eigen::Vector2d plus_y = camera.ProjectToPixel({0.0, 0.1, -0.5});
  EXPECT_NEAR(origin.x(), 100.0, 1e-9);
  EXPECT_NEAR(origin.y(), 50.0, 1e-9);
  EXPECT_NEAR(plus_x.x() - origin.x(), 10.0, 1e-9);
  EXPECT_NEAR(plus_x.y() - origin.y(), 0.0, 1e-9);
  EXPECT_NEAR(plus_y.y() - origin.y(), 10.0, 1e-9);
}

class O3RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new core::Scenario(testing::LoadTest("O3"));
    trajectory_ = new core::Trajectory(analytic::SimulatePlanar(*scenario_));
  }
  static void TearDownTestSuite() {
    delete scenario_;
    delete trajectory_;
  }
  static Panel PanelAt(const SnapshotBuilder& builder, double t_s, int w, int h) {
    GroundBox box;
    for (int i = 0; i <= 20; ++i) box.AddFootprints(builder.At(builder.EndTime_s() * i / 20));
    Panel panel;
    panel.camera = FitOverheadCamera(box, w, h);
    panel.frame = builder.At(t_s);
    return panel;
  }
  static core::Scenario* scenario_;
  static core::Trajectory* trajectory_;
};
core::Scenario* O3RenderTest::scenario_ = nullptr;
core::Trajectory* O3RenderTest::trajectory_ = nullptr;

using testing::CountNear;

TEST_F(O3RenderTest, AFrameShowsTwoVehiclesAndFourMarkers) {
  const SnapshotBuilder builder(*scenario_, *trajectory_);
  FrameRenderer renderer(640, 360);
  const Image image =
      renderer.Render({PanelAt(builder, builder.PeakContactForceTime_s(), 640, 360)});
  const auto markers = FindMarkers(image, RendererMarkerColors());
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(markers[k].found) << "marker " << k;
  // Each body covers thousands of pixels of its paint (top faces keep the paint colour).
  const SnapshotOptions colors;
  constexpr int kMinBodyPixels = 2000;
  EXPECT_GT(CountNear(image, colors.bullet_color, 4), kMinBodyPixels);
  EXPECT_GT(CountNear(image, colors.target_color, 4), kMinBodyPixels);
  // The contact is on at peak force: the arrow's colour is present.
  EXPECT_GT(CountNear(image, SceneStyle{}.arrow, 4), 20);
}

TEST_F(O3RenderTest, TheSameRunRendersIdenticalFramesTwice) {
  const SnapshotBuilder builder(*scenario_, *trajectory_);
  std::vector<std::uint64_t> first, second;
  for (int pass = 0; pass < 2; ++pass) {
    FrameRenderer renderer(320, 180);  // a fresh context each pass
    for (double t_s : {0.0, 0.3, 0.9}) {
      std::vector<Panel> panels;
      for (const PanelRect& r : GridLayout(320, 180, 2, 1)) {
        Panel p = PanelAt(builder, t_s, r.width_px, r.height_px);
        p.left_px = r.left_px;
        p.top_px = r.top_px;
        panels.push_back(p);
      }
      panels[1].camera = FitPerspectiveCamera(GroundBox{-5, 3, -3, 1, false}, -1, 159, 180);
      (pass == 0 ? first : second).push_back(HashImage(renderer.Render(panels)));
    }
  }
  EXPECT_EQ(first, second);
  EXPECT_NE(first[0], first[1]);  // frames differ over time
}

}  // namespace
}  // namespace sideswipe::render
