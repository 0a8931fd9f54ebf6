// Scene triangles (see scene_geometry.h). Heights above the ground h map to inertial z = -h.
#include "render/scene_geometry.h"

#include <algorithm>
#include <cmath>

namespace sideswipe::render {
namespace {

using Eigen::Vector3d;

/// Segments of a marker disk: fine enough that the polygon's centroid is the circle's.
constexpr int kDiskSegments = 48;

/// Heights of the drawn layers above the ground [m].
constexpr double kGridLift_m = 0.003;
constexpr double kGroundClearance_m = 0.18;
constexpr double kBeltFraction = 0.58;  ///< Lower body top as a fraction of the height [-].
constexpr double kPlanLift_m = 0.004;   ///< Wheel plan, lamps, trace above the lower body [m].

Rgb8 Shade(Rgb8 c, double factor) {
  auto channel = [factor](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * factor), 0L, 255L));
  };
  return {channel(c.r), channel(c.g), channel(c.b)};
}

/// A vehicle's pose: body-frame (x, y) and height h to an inertial point.
struct Pose {
  double x_m, y_m, c, s;
  explicit Pose(const VehicleSnapshot& v)
      : x_m(v.x_m), y_m(v.y_m), c(std::cos(v.psi_rad)), s(std::sin(v.psi_rad)) {}
  Vector3d At(double bx, double by, double h) const {
    return {x_m + c * bx - s * by, y_m + s * bx + c * by, -h};
  }
};

/// A box aligned with the body axes: x in [x0, x1], y in [y0, y1], height in [h0, h1].
void AddBox(const Pose& pose, double x0, double x1, double y0, double y1, double h0, double h1,
            Rgb8 top, Rgb8 sides, TriangleBatch& out) {
  const Vector3d p[8] = {pose.At(x0, y0, h0), pose.At(x1, y0, h0), pose.At(x1, y1, h0),
                         pose.At(x0, y1, h0), pose.At(x0, y0, h1), pose.At(x1, y0, h1),
                         pose.At(x1, y1, h1), pose.At(x0, y1, h1)};
  out.AddQuad(p[4], p[5], p[6], p[7], top);
  out.AddQuad(p[0], p[1], p[5], p[4], Shade(sides, 0.80));  // left side (y0)
  out.AddQuad(p[3], p[2], p[6], p[7], Shade(sides, 0.80));  // right side (y1)
  out.AddQuad(p[1], p[2], p[6], p[5], Shade(sides, 0.92));  // front (x1)
  out.AddQuad(p[0], p[3], p[7], p[4], Shade(sides, 0.70));  // rear (x0)
}

/// A flat rectangle in the body frame at height h.
void AddPlate(const Pose& pose, double x0, double x1, double y0, double y1, double h, Rgb8 color,
              TriangleBatch& out) {
  out.AddQuad(pose.At(x0, y0, h), pose.At(x1, y0, h), pose.At(x1, y1, h), pose.At(x0, y1, h),
              color);
}

/// A horizontal disk centred on inertial (x, y) at height h.
void AddDisk(double x_m, double y_m, double radius_m, double h, Rgb8 color, TriangleBatch& out) {
  const Vector3d center(x_m, y_m, -h);
  for (int i = 0; i < kDiskSegments; ++i) {
    const double a0 = 2.0 * M_PI * i / kDiskSegments;
    const double a1 = 2.0 * M_PI * (i + 1) / kDiskSegments;
    out.AddTriangle(center, {x_m + radius_m * std::cos(a0), y_m + radius_m * std::sin(a0), -h},
                    {x_m + radius_m * std::cos(a1), y_m + radius_m * std::sin(a1), -h}, color);
  }
}

/// A band of `width_m` along inertial polyline segment a-b at height h.
void AddBand(const Vector3d& a, const Vector3d& b, double width_m, Rgb8 color, TriangleBatch& out) {
  Vector3d d = b - a;
  d.z() = 0.0;
  const double length = d.norm();
  if (length < 1e-9) return;
  const Vector3d n = Vector3d(-d.y(), d.x(), 0.0) * (0.5 * width_m / length);
  out.AddQuad(a - n, b - n, b + n, a + n, color);
}

/// Flat grid-line quads over the square of half size `half_m` around (cx, cy).
void AddGround(double cx_m, double cy_m, double half_m, double line_m, bool overhead,
               const SceneStyle& style, TriangleBatch& out) {
  const double ground_half_m = std::max(half_m, 150.0);
  if (!overhead)
    out.AddQuad({cx_m - ground_half_m, cy_m - ground_half_m, 0.0},
                {cx_m + ground_half_m, cy_m - ground_half_m, 0.0},
                {cx_m + ground_half_m, cy_m + ground_half_m, 0.0},
                {cx_m - ground_half_m, cy_m + ground_half_m, 0.0}, style.ground);
  const double step = style.grid_spacing_m;
  const double x0 = std::floor((cx_m - half_m) / step) * step;
  const double y0 = std::floor((cy_m - half_m) / step) * step;
  const double x1 = cx_m + half_m;
  const double y1 = cy_m + half_m;
  const double w = 0.5 * line_m;
  const double z = -kGridLift_m;
  for (double x = x0; x <= x1; x += step) {
    out.AddQuad({x - w, y0, z}, {x + w, y0, z}, {x + w, y1, z}, {x - w, y1, z}, style.grid);
  }
  for (double y = y0; y <= y1; y += step) {
    out.AddQuad({x0, y - w, z}, {x1, y - w, z}, {x1, y + w, z}, {x0, y + w, z}, style.grid);
  }
}

double BeltHeight_m(const VehicleSnapshot& v) { return kBeltFraction * v.height_m; }

void AddVehicle(const VehicleSnapshot& v, bool overhead, double lift_m, const SceneStyle& style,
                TriangleBatch& out) {
  const Pose pose(v);
  const double half_w = 0.5 * v.width_m;
  const double belt = BeltHeight_m(v) + lift_m;
  // Lower body, then the cabin: inset at the sides, over the middle of the car and always
  // covering the roof markers.
  AddBox(pose, v.rear_x_m, v.front_x_m, -half_w, half_w, kGroundClearance_m, belt, v.body_color,
         v.body_color, out);
  const double mid = 0.5 * (v.front_x_m + v.rear_x_m);
  const double marker_reach =
      std::max(std::abs(v.markers_body_m[0].x), std::abs(v.markers_body_m[1].x)) +
      v.marker_radius_m + 0.1;
  const double cabin_x0 = std::min(mid - 0.23 * v.length_m, -marker_reach);
  const double cabin_x1 = std::max(mid + 0.17 * v.length_m, marker_reach);
  const double inset = 0.09 * v.width_m;
  AddBox(pose, cabin_x0, cabin_x1, -half_w + inset, half_w - inset, belt, v.height_m + lift_m,
         Shade(v.body_color, 1.12), style.glass, out);
  // Wheels: real tires in perspective, a plan view on the lower body overhead.
  for (const Point2& w : v.wheels_body_m) {
    const double r = v.wheel_radius_m;
    const double hw = 0.5 * v.wheel_width_m;
    if (overhead) {
      AddPlate(pose, w.x - r, w.x + r, w.y - hw, w.y + hw, belt + kPlanLift_m, style.wheel, out);
    } else {
      AddBox(pose, w.x - r, w.x + r, w.y - hw, w.y + hw, 0.0, 2.0 * r, Shade(style.wheel, 1.4),
             style.wheel, out);
    }
  }
  // Head lamps on the front of the lower body's top.
  for (double side : {-1.0, 1.0}) {
    const double y_in = side * (half_w - 0.30);
    const double y_out = side * (half_w - 0.08);
    AddPlate(pose, v.front_x_m - 0.12, v.front_x_m - 0.02, std::min(y_in, y_out),
             std::max(y_in, y_out), belt + kPlanLift_m, style.lamp, out);
  }
  // Roof markers, on top of everything.
  for (int i = 0; i < 2; ++i) {
    const Vector3d p = pose.At(v.markers_body_m[i].x, v.markers_body_m[i].y, 0.0);
    AddDisk(p.x(), p.y(), v.marker_radius_m, v.height_m + lift_m + 0.005, v.marker_colors[i], out);
  }
}

/// A target-frame polyline drawn as a band at height `h_top` just inside the side line (above the
/// bodies, since the bullet's corner overlaps the side line while in contact) and as a strip on the
/// side face.
void AddSidePolyline(const VehicleSnapshot& target, const std::vector<Point2>& points_target_m,
                     double h_top, double band_width_m, bool side_strip, Rgb8 color,
                     TriangleBatch& out) {
  if (points_target_m.empty()) return;
  const Pose pose(target);
  constexpr double kMinLength_m = 0.01;
  std::vector<Point2> points = points_target_m;
  if (points.size() == 1) points.push_back({points[0].x + kMinLength_m, points[0].y});
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Point2& a = points[i];
    const Point2& b = points[i + 1];
    // Inward by half a band so the band's outer edge is the side line.
    const double inward = a.y < 0.0 ? 0.5 * band_width_m : -0.5 * band_width_m;
    AddBand(pose.At(a.x, a.y + inward, h_top), pose.At(b.x, b.y + inward, h_top), band_width_m,
            color, out);
    if (!side_strip) continue;
    // Vertical strip just outside the side face, over the door-crease height.
    const double outward = a.y < 0.0 ? -0.004 : 0.004;
    out.AddQuad(pose.At(a.x, a.y + outward, 0.32), pose.At(b.x, b.y + outward, 0.32),
                pose.At(b.x, b.y + outward, 0.62), pose.At(a.x, a.y + outward, 0.62), color);
  }
}

void AddContact(const FrameSnapshot& frame, const SceneStyle& style, TriangleBatch& out) {
  const ContactSnapshot& c = frame.contact;
  // Annotations lie above both lower bodies (the bullet's is lifted 1 cm), below the cabins.
  const double h = std::max(BeltHeight_m(frame.bullet), BeltHeight_m(frame.target)) + 0.04;
  AddSidePolyline(frame.target, c.damage_trace_target_m, h - 0.01, 0.06, true, style.trace, out);
  AddSidePolyline(frame.target, c.crush_profile_target_m, h - 0.005, 0.03, false, style.crush, out);
  if (!c.active) return;
  const Point2 tip = c.point_inertial_m;
  const Point2 f = c.force_on_target_inertial_N;
  const double f_N = std::hypot(f.x, f.y);
  const double length_m = std::min(f_N / style.arrow_N_per_m, style.arrow_max_length_m);
  if (length_m > 0.02) {
    const double ux = f.x / f_N;
    const double uy = f.y / f_N;
    const double head_m = std::min(0.22, 0.6 * length_m);
    const Vector3d tip3(tip.x, tip.y, -h);
    const Vector3d base(tip.x - ux * head_m, tip.y - uy * head_m, -h);
    const Vector3d tail(tip.x - ux * length_m, tip.y - uy * length_m, -h);
    const Vector3d across(-uy, ux, 0.0);
    AddBand(tail, base, 0.07, style.arrow, out);
    out.AddTriangle(tip3, base + 0.11 * across, base - 0.11 * across, style.arrow);
  }
  AddDisk(tip.x, tip.y, 0.075, h + 0.002, Shade(style.trace, 0.5), out);
  AddDisk(tip.x, tip.y, 0.05, h + 0.004, style.contact_point, out);
}

}  // namespace

void BuildSceneGeometry(const FrameSnapshot& frame, const Camera& camera, const SceneStyle& style,
                        TriangleBatch& out) {
  const bool overhead = camera.kind == ViewKind::kOverhead;
  double cx_m = frame.target.x_m;
  double cy_m = frame.target.y_m;
  double half_m = style.grid_half_extent_m;
  double line_m = style.grid_line_width_m;
  if (overhead) {
    // The view centre and half diagonal from the camera matrix (eye x = x - cx, eye y = cy - y).
    cx_m = -camera.view(0, 3);
    cy_m = camera.view(1, 3);
    half_m = 0.5 * std::hypot(camera.width_px, camera.height_px) * camera.scale_m_per_px + 1.0;
    line_m = style.grid_line_width_px * camera.scale_m_per_px;
  }
  AddGround(cx_m, cy_m, half_m, line_m, overhead, style, out);
  AddVehicle(frame.target, overhead, 0.0, style, out);
  // The bullet a centimetre higher, so overlapping bodies never fight over depth.
  AddVehicle(frame.bullet, overhead, 0.01, style, out);
  AddContact(frame, style, out);
}

}  // namespace sideswipe::render
