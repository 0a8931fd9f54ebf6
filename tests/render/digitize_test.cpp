// Digitiser tests: smoothed differencing is exact on polynomials within the fit's order; and the
// whole digitiser (render overhead frames, find markers, recover pose and velocity) recovers a
// known synthetic motion within the issue's bounds at 250 frames/s and 6 mm a pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "render/camera.h"
#include "render/digitize_kinematics.h"
#include "render/frame_renderer.h"
#include "render/local_polynomial.h"
#include "render/marker_finder.h"
#include "render/snapshot_builder.h"
#include "tests/render/digitize_check.h"
#include "tests/render/synthetic_motion.h"

namespace sideswipe::render {
namespace {

TEST(LocalPolynomialTest, QuadraticFitDifferentiatesAQuadraticExactly) {
  std::vector<double> t, y;
  for (int i = 0; i < 50; ++i) {
    t.push_back(i * 0.004);
    y.push_back(0.3 - 1.2 * t.back() + 2.5 * t.back() * t.back());
  }
  const LocalFit fit = FitLocalPolynomial(t, y, {}, 5, 2);
  constexpr double kRoundOff = 1e-9;  // normal equations in a scaled time variable
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(fit.valid[i]);
    EXPECT_NEAR(fit.value[i], y[i], kRoundOff);
    EXPECT_NEAR(fit.derivative[i], -1.2 + 5.0 * t[i], kRoundOff) << i;
  }
}

TEST(LocalPolynomialTest, MissingSamplesAreLeftOutNotFilled) {
  std::vector<double> t, y;
  std::vector<bool> valid;
  for (int i = 0; i < 30; ++i) {
    t.push_back(i * 0.01);
    y.push_back(2.0 * t.back());
    valid.push_back(i % 7 != 3);
  }
  y[3] = 1e6;  // a missing sample's value must not matter
  const LocalFit fit = FitLocalPolynomial(t, y, valid, 4, 2);
  EXPECT_FALSE(fit.valid[3]);
  EXPECT_NEAR(fit.derivative[12], 2.0, 1e-9);
}

TEST(DigitizeTest, RecoversAKnownSyntheticMotionWithinTheIssueBounds) {
  // Target speeds up from 0.6 m/s and turns at up to 10 deg/s; the bullet slows from 1.5 m/s,
  // slides sideways and turns the other way: every quantity changes within the 0.6 s.
  testing::BodyMotion target{0.4,
                             0.3,
                             0.05,
                             [](double t) { return 0.6 + 1.6 * t; },
                             [](double t) { return 0.1 * t; },
                             [](double t) { return 0.17 * std::sin(4.0 * t); }};
  testing::BodyMotion bullet{-0.9,
                             -2.3,
                             0.26,
                             [](double t) { return 1.5 - 2.2 * t; },
                             [](double t) { return -0.2 * t * t; },
                             [](double t) { return -0.12 + 0.1 * t; }};
  const double duration_s = 0.6;
  const core::Trajectory truth = testing::IntegrateMotion(bullet, target, duration_s);
  const core::Scenario scenario = testing::LoadTest("O3");
  const SnapshotBuilder builder(scenario, truth);

  DigitizeOptions options;
  options.scale_m_per_px = 0.006;
  options.fps = 250.0;
  // Markers only need to be in view: 960x540 at 6 mm/px covers 5.8 m x 3.2 m around them.
  const int w = 960, h = 540;
  FrameRenderer renderer(w, h);
  Panel panel;
  panel.camera = OverheadCamera(0.0, -1.0, options.scale_m_per_px, w, h);
  const int frames = static_cast<int>(duration_s * options.fps) + 1;
  const DigitizeComparison c =
      testing::DigitizeAndCheck(builder, renderer, panel, frames, options, truth);
  // The camera's translation is recovered: image origin (top-left) in inertial coordinates.
  constexpr double kOffsetTolerance_m = 0.002;
  EXPECT_NEAR(c.offset_x_m, 0.0 - 0.5 * w * options.scale_m_per_px, kOffsetTolerance_m);
  EXPECT_NEAR(c.offset_y_m, -1.0 - 0.5 * h * options.scale_m_per_px, kOffsetTolerance_m);
}

}  // namespace
}  // namespace sideswipe::render
