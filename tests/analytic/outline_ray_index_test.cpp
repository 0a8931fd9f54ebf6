// Verifies analytic::EdgeRayIndex (analytic/outline_ray_index.h): a point on an outline's edge gets
// the same two rays and, to round-off, the same weight from its edge as from its angle (atan2),
// and the nearer of the two rays from the bracket alone, on a car's rectangle, on a bullet outline
// with its extended corner moved out (a skewed quadrilateral), at every ray spacing the scene files
// allow, points on the rays and at the vertices included.
#include "analytic/outline_ray_index.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace sideswipe::analytic {
namespace {

/// Weight agreement: both are phi/dpsi to within a few rounding steps of phi (about 1e-15 rad)
/// over dpsi (at least 1 deg) [-].
constexpr double kWeightTolerance = 1e-12;

struct Outline {
  std::vector<std::array<double, 2>> polygon_m;
  std::vector<std::array<double, 2>> normal;
  std::vector<double> offset_m;
};

Outline OutlineOf(std::vector<std::array<double, 2>> polygon_m) {
  Outline o{std::move(polygon_m), {}, {}};
  const std::size_t n = o.polygon_m.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = o.polygon_m[k];
    const auto& b = o.polygon_m[(k + 1) % n];
    double nx = b[1] - a[1], ny = -(b[0] - a[0]);
    const double len = std::hypot(nx, ny);
    nx /= len;
    ny /= len;
    if (nx * a[0] + ny * a[1] < 0.0) {
      nx = -nx;
      ny = -ny;
    }
    o.normal.push_back({nx, ny});
    o.offset_m.push_back(nx * a[0] + ny * a[1]);
  }
  return o;
}

/// Checks points along every edge (the vertices and the rays' own crossings included).
void CheckOutline(const Outline& o, int count) {
  const EdgeRayIndex index(o.polygon_m, o.normal, o.offset_m, count);
  const std::size_t n = o.polygon_m.size();
  int located = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = o.polygon_m[k];
    const auto& b = o.polygon_m[(k + 1) % n];
    std::vector<std::array<double, 2>> points;
    for (int i = 0; i <= 1000; ++i) {
      const double f = i / 1000.0;
      points.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])});
    }
    // Where the rays cross the edge: weight 0 by angle, or just below 1.
    const double nx = o.normal[k][0], ny = o.normal[k][1], d = o.offset_m[k];
    for (int j = 0; j < count; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / count;
      const double facing = nx * std::cos(angle) + ny * std::sin(angle);
      if (facing > 0.05)
        points.push_back({d / facing * std::cos(angle), d / facing * std::sin(angle)});
    }
    for (const auto& p : points) {
      const RayPosition by_angle = RayPositionByAngle(p[0], p[1], count);
      RayPosition by_edge;
      if (!index.Locate(k, -ny * p[0] + nx * p[1], by_edge)) continue;
      ++located;
      // The same place: the same rays, or the neighbouring bracket at a ray (weight 0 against 1).
      const double angle_by_edge = by_edge.ray + by_edge.weight;
      double angle_by_angle = by_angle.ray + by_angle.weight;
      if (angle_by_angle - angle_by_edge > count / 2.0) angle_by_angle -= count;
      if (angle_by_edge - angle_by_angle > count / 2.0) angle_by_angle += count;
      EXPECT_NEAR(angle_by_edge, angle_by_angle, kWeightTolerance)
          << "edge " << k << " point (" << p[0] << ", " << p[1] << ") of " << count << " rays";
      if (by_edge.ray == by_angle.ray) {
        EXPECT_EQ(by_edge.next, by_angle.next);
        EXPECT_NEAR(by_edge.weight, by_angle.weight, kWeightTolerance);
      }
      // The nearer ray from the bracket alone: the angle's nearest ray, or left open.
      RayBracket bracket;
      ASSERT_TRUE(index.Bracket(k, -ny * p[0] + nx * p[1], bracket));
      EXPECT_EQ(bracket.ray, by_edge.ray);
      if (bracket.nearest >= 0) {
        EXPECT_EQ(bracket.nearest, by_angle.weight < 0.5 ? by_angle.ray : by_angle.next)
            << "edge " << k << " point (" << p[0] << ", " << p[1] << ") of " << count << " rays";
      } else {
        EXPECT_NEAR(by_edge.weight, 0.5, 1e-6);
      }
      EXPECT_GE(by_edge.weight, -kWeightTolerance);
      EXPECT_LT(by_edge.weight, 1.0 + kWeightTolerance);
    }
  }
  // Every point of every edge of these outlines has an index.
  EXPECT_GE(located, static_cast<int>(n) * 1001);
}

// A Taurus-sized rectangle, CG 0.44 m ahead of the box's centre (the shape the crush model uses).
TEST(EdgeRayIndex, RectangleEdgesGiveTheRaysOfTheAngle) {
  const Outline car = OutlineOf({{2.50, 0.93}, {2.50, -0.93}, {-2.61, -0.93}, {-2.61, 0.93}});
  for (const int count : {72, 90, 120, 180, 360}) CheckOutline(car, count);
}

// The bullet with its right front corner moved 0.20 m forward and outboard (the M series).
TEST(EdgeRayIndex, SkewedQuadrilateralEdgesGiveTheRaysOfTheAngle) {
  const Outline bullet = OutlineOf({{2.50, 0.93}, {2.70, -1.13}, {-2.61, -0.93}, {-2.61, 0.93}});
  for (const int count : {72, 180, 360}) CheckOutline(bullet, count);
}

// A spacing beyond the series' reach leaves every edge to the angle lookup.
TEST(EdgeRayIndex, CoarseSpacingHasNoIndex) {
  const Outline car = OutlineOf({{2.5, 0.9}, {2.5, -0.9}, {-2.5, -0.9}, {-2.5, 0.9}});
  const EdgeRayIndex index(car.polygon_m, car.normal, car.offset_m, 36);
  RayPosition p;
  for (std::size_t k = 0; k < 4; ++k) EXPECT_FALSE(index.Locate(k, 0.0, p));
}

}  // namespace
}  // namespace sideswipe::analytic
