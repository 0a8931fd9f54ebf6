// The presentation view's scene (see presentation_geometry.h). Heights h above the ground are
// inertial z = -h; road coordinates (s along the lanes, d to their right) start at the road origin.
#include "render/presentation_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/bitmap_font.h"

namespace sideswipe::render {
namespace {

using Eigen::Vector3d;

/// Extent of the drawn world around the eye [m]; the camera's far plane is 300 m.
constexpr double kSkyRadius_m = 250.0;
constexpr double kGroundHalf_m = 285.0;
/// Lifts of the flat layers above the ground, so they never fight over depth [m].
constexpr double kRoadLift_m = 0.003;
constexpr double kPaintLift_m = 0.006;
constexpr double kScaleLift_m = 0.008;
constexpr double kShadowLift_m = 0.010;

Rgb8 Scale(Rgb8 c, double k) {
  auto ch = [k](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * k), 0L, 255L));
  };
  return {ch(c.r), ch(c.g), ch(c.b)};
}

/// The road's frame: s along the lanes, d to their right, on the ground.
struct RoadFrame {
  Vector3d origin, along, right;
  explicit RoadFrame(const RoadSnapshot& road)
      : origin(road.origin_m.x, road.origin_m.y, 0.0),
        along(std::cos(road.heading_rad), std::sin(road.heading_rad), 0.0),
        right(-std::sin(road.heading_rad), std::cos(road.heading_rad), 0.0) {}
  Vector3d At(double s, double d, double h) const {
    return origin + s * along + d * right + Vector3d(0, 0, -h);
  }
  double S(const Vector3d& p) const { return (p - origin).dot(along); }
};

/// A flat rectangle s in [s0, s1], d in [d0, d1] at height h, unlit.
void RoadRect(const RoadFrame& road, double s0, double s1, double d0, double d1, double h,
              Rgb8 color, TriangleBatch& out) {
  out.AddQuad(road.At(s0, d0, h), road.At(s1, d0, h), road.At(s1, d1, h), road.At(s0, d1, h),
              color);
}

/// A prism: the convex polygon `base` (in order) swept by `extrude`, lit.
void AddPrism(const std::vector<Vector3d>& base, const Vector3d& extrude, Rgb8 color,
              LitMesh& mesh) {
  Vector3d centre = Vector3d::Zero();
  for (const Vector3d& p : base) centre += p;
  centre = centre / static_cast<double>(base.size()) + 0.5 * extrude;
  std::vector<Vector3d> top;
  for (const Vector3d& p : base) top.push_back(p + extrude);
  mesh.Polygon(base, color, -extrude);
  mesh.Polygon(top, color, extrude);
  for (std::size_t i = 0; i < base.size(); ++i) {
    const std::size_t j = (i + 1) % base.size();
    const Vector3d mid = 0.5 * (base[i] + base[j]) + 0.5 * extrude;
    mesh.Quad(base[i], base[j], top[j], top[i], color, mid - centre);
  }
}

void AddSky(const Vector3d& eye, const PresentationStyle& style, TriangleBatch& out) {
  constexpr int kSides = 8;
  const double low = 1.0, high = 160.0;  // below the ground to well above the view [m]
  for (int k = 0; k < kSides; ++k) {
    const double a0 = 2.0 * M_PI * k / kSides, a1 = 2.0 * M_PI * (k + 1) / kSides;
    const Vector3d p0(eye.x() + kSkyRadius_m * std::cos(a0), eye.y() + kSkyRadius_m * std::sin(a0),
                      0.0);
    const Vector3d p1(eye.x() + kSkyRadius_m * std::cos(a1), eye.y() + kSkyRadius_m * std::sin(a1),
                      0.0);
    const Vector3d down(0, 0, low), up(0, 0, -high);
    out.AddShadedTriangle(p0 + down, style.sky_horizon, p1 + down, style.sky_horizon, p1 + up,
                          style.sky_zenith);
    out.AddShadedTriangle(p0 + down, style.sky_horizon, p1 + up, style.sky_zenith, p0 + up,
                          style.sky_zenith);
  }
}

/// `text` laid on the ground centred on `anchor`, its rows running along `down` and its columns
/// along `right` (unit ground vectors), one font pixel `pixel_m` metres.
void AddGroundText(const std::string& text, const Vector3d& anchor, const Vector3d& right,
                   const Vector3d& down, double pixel_m, Rgb8 color, TriangleBatch& out) {
  TriangleBatch glyphs;
  AddText(text, 0.0, 0.0, 1.0, color, glyphs);
  const double half_w = 0.5 * TextWidth_px(text, 1.0), half_h = 0.5 * kGlyphHeight;
  const std::vector<Vertex>& g = glyphs.vertices();
  for (std::size_t i = 0; i + 2 < g.size(); i += 3) {
    Vector3d p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] =
          anchor + (g[i + k].x - half_w) * pixel_m * right + (g[i + k].y - half_h) * pixel_m * down;
    }
    out.AddTriangle(p[0], p[1], p[2], color);
  }
}

}  // namespace

void AddPresentationGround(const FrameSnapshot& frame, const Camera& camera,
                           const PresentationStyle& style, TriangleBatch& out) {
  const Vector3d eye = EyeOf(camera);
  AddSky(eye, style, out);
  out.AddQuad({eye.x() - kGroundHalf_m, eye.y() - kGroundHalf_m, 0.0},
              {eye.x() + kGroundHalf_m, eye.y() - kGroundHalf_m, 0.0},
              {eye.x() + kGroundHalf_m, eye.y() + kGroundHalf_m, 0.0},
              {eye.x() - kGroundHalf_m, eye.y() + kGroundHalf_m, 0.0}, style.grass);
  const RoadSnapshot& r = frame.road;
  const RoadFrame road(r);
  const double lw = r.lane_width_m;
  const double s_eye = road.S(Vector3d(eye.x(), eye.y(), 0.0));
  const double edge = 1.5 * lw;
  RoadRect(road, s_eye - kGroundHalf_m, s_eye + kGroundHalf_m, -edge - 0.6, edge + 0.6, kRoadLift_m,
           style.asphalt, out);
  // Solid edge lines and dashed lane lines (3 m dashes every 9 m, fixed to the road).
  constexpr double kLine_m = 0.14, kDash_m = 3.0, kPeriod_m = 9.0, kDashReach_m = 120.0;
  for (double d : {-edge, edge}) {
    RoadRect(road, s_eye - kGroundHalf_m, s_eye + kGroundHalf_m, d - 0.5 * kLine_m,
             d + 0.5 * kLine_m, kPaintLift_m, style.lane_paint, out);
  }
  const double first = std::floor((s_eye - kDashReach_m) / kPeriod_m) * kPeriod_m;
  for (double s = first; s < s_eye + kDashReach_m; s += kPeriod_m) {
    for (double d : {-0.5 * lw, 0.5 * lw}) {
      RoadRect(road, s, s + kDash_m, d - 0.5 * kLine_m, d + 0.5 * kLine_m, kPaintLift_m,
               style.lane_paint, out);
    }
  }
  // The scale bar: 1 m blocks beside the event in the far lane (the camera is on the struck side),
  // near its edge line, labelled every metre so the labels read upright from the camera.
  const double side = r.struck_side_sign < 0 ? 1.0 : -1.0;
  const double d_bar = side * (edge - 0.55);
  const double n = std::max(1.0, std::round(style.scale_bar_m));
  const double s0 = -0.5 * n;
  for (int k = 0; k < static_cast<int>(n); ++k) {
    RoadRect(road, s0 + k, s0 + k + 1, d_bar - 0.12, d_bar + 0.12, kScaleLift_m,
             k % 2 ? style.scale_light : style.scale_dark, out);
  }
  const Eigen::Matrix3d rot = camera.view.block<3, 3>(0, 0);
  Vector3d right = rot.row(0).transpose();
  Vector3d toward = -rot.row(2).transpose();  // eye forward
  right.z() = 0.0;
  toward.z() = 0.0;
  if (right.norm() > 1e-6 && toward.norm() > 1e-6) {
    right.normalize();
    const Vector3d down = -toward.normalized();
    for (int k = 0; k <= static_cast<int>(n); ++k) {
      const std::string label =
          k == static_cast<int>(n) ? std::to_string(k) + " M" : std::to_string(k);
      AddGroundText(label, road.At(s0 + k, d_bar - side * 0.42, kScaleLift_m), right, down, 0.035,
                    style.scale_light, out);
    }
  }
}

void AddVehicleShadow(const VehicleSnapshot& v, const PresentationStyle& style,
                      TriangleBatch& out) {
  const Vector3d sun = style.lighting.to_sun_inertial;
  const double reach = 0.45 / std::max(0.2, -sun.z());  // shadow of the body's middle height
  const double ox = -sun.x() * reach, oy = -sun.y() * reach;
  const double c = std::cos(v.psi_rad), s = std::sin(v.psi_rad);
  auto at = [&](double bx, double by, double dx, double dy) {
    return Vector3d(v.x_m + c * bx - s * by + dx, v.y_m + s * bx + c * by + dy, -kShadowLift_m);
  };
  const double m = 0.06, hw = 0.5 * v.width_m + m;
  out.AddQuad(at(v.rear_x_m - m, -hw, ox, oy), at(v.front_x_m + m, -hw, ox, oy),
              at(v.front_x_m + m, hw, ox, oy), at(v.rear_x_m - m, hw, ox, oy),
              Scale(style.asphalt, 0.45));
}

namespace {

double ContactHeight_m(const FrameSnapshot& frame, const PresentationStyle& style) {
  const VehicleSnapshot& t = frame.target;
  const double h =
      frame.contact.height_m > 0.0 ? frame.contact.height_m : style.default_contact_height_m;
  const double lo = t.sill_height_m + style.trace_half_height_m + 0.02;
  const double hi = t.belt_height_m - style.trace_half_height_m - 0.02;
  return lo < hi ? std::clamp(h, lo, hi) : 0.5 * (t.sill_height_m + t.belt_height_m);
}

}  // namespace

void AddDamageTrace(const FrameSnapshot& frame, const PresentationStyle& style, LitMesh& mesh) {
  std::vector<Point2> points = frame.contact.damage_trace_target_m;
  if (points.empty()) return;
  if (points.size() == 1) points.push_back({points[0].x + 0.01, points[0].y});
  const BodyPose pose(frame.target, true);
  const VehicleProfile profile = VehicleProfileOf(frame.target);
  const double h = ContactHeight_m(frame, style), dh = style.trace_half_height_m;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Point2& a = points[i];
    const Point2& b = points[i + 1];
    const double side = a.y < 0.0 ? -1.0 : 1.0;
    const double y = a.y + side * 0.006;
    // On the panel only: above a wheel arch's cut, not across the opening.
    const double la = std::max(h - dh, profile.Bottom(a.x)),
                 lb = std::max(h - dh, profile.Bottom(b.x));
    if (la < h + dh && lb < h + dh) {
      mesh.Quad(pose.At(a.x, y, la), pose.At(b.x, y, lb), pose.At(b.x, y, h + dh),
                pose.At(a.x, y, h + dh), style.trace, pose.Direction(0, side, 0));
    }
    // Repeated on the bevel along the side's top edge, which a raised camera sees past the
    // striking vehicle.
    const double hw = 0.5 * frame.target.width_m, ch = kChamfer_m, out = 0.005;
    const double ta = profile.Top(a.x), tb = profile.Top(b.x);
    mesh.Quad(pose.At(a.x, side * (hw + out), ta - ch), pose.At(b.x, side * (hw + out), tb - ch),
              pose.At(b.x, side * (hw - ch + out), tb + out),
              pose.At(a.x, side * (hw - ch + out), ta + out), style.trace,
              pose.Direction(0, side, 1));
  }
}

void AddContactForce(const FrameSnapshot& frame, const PresentationStyle& style, LitMesh& mesh) {
  const ContactSnapshot& c = frame.contact;
  if (!c.active) return;
  const double h_contact = ContactHeight_m(frame, style);
  const double h_arrow = std::max(frame.bullet.height_m, frame.target.height_m) + 0.45;
  const Vector3d at_contact(c.point_inertial_m.x, c.point_inertial_m.y, -h_contact);
  // The contact point and a stalk up to the arrow.
  constexpr double kStalk_m = 0.018;
  AddPrism(
      {at_contact + Vector3d(-kStalk_m, -kStalk_m, 0),
       at_contact + Vector3d(kStalk_m, -kStalk_m, 0), at_contact + Vector3d(kStalk_m, kStalk_m, 0),
       at_contact + Vector3d(-kStalk_m, kStalk_m, 0)},
      Vector3d(0, 0, -(h_arrow - h_contact)), style.arrow, mesh);
  constexpr double kDot_m = 0.06;
  AddPrism({at_contact + Vector3d(-kDot_m, -kDot_m, kDot_m),
            at_contact + Vector3d(kDot_m, -kDot_m, kDot_m),
            at_contact + Vector3d(kDot_m, kDot_m, kDot_m),
            at_contact + Vector3d(-kDot_m, kDot_m, kDot_m)},
           Vector3d(0, 0, -2 * kDot_m), style.contact_point, mesh);
  const double f_N = std::hypot(c.force_on_target_inertial_N.x, c.force_on_target_inertial_N.y);
  const double length_m = std::min(f_N / style.arrow_N_per_m, style.arrow_max_length_m);
  if (!(length_m > 0.03)) return;
  const Vector3d u(c.force_on_target_inertial_N.x / f_N, c.force_on_target_inertial_N.y / f_N, 0);
  const Vector3d across(-u.y(), u.x(), 0.0);
  const Vector3d tip(at_contact.x(), at_contact.y(), -h_arrow);
  const double head_m = std::min(0.35, 0.5 * length_m);
  const Vector3d base = tip - head_m * u, tail = tip - length_m * u;
  constexpr double kHalf_m = 0.05;
  const Vector3d lift(0, 0, -2 * kHalf_m), drop(0, 0, kHalf_m);
  AddPrism({tail - kHalf_m * across + drop, base - kHalf_m * across + drop,
            base + kHalf_m * across + drop, tail + kHalf_m * across + drop},
           lift, style.arrow, mesh);
  AddPrism({base - 0.16 * across + drop, tip + drop, base + 0.16 * across + drop}, lift,
           style.arrow, mesh);
}

Eigen::Vector3d EyeOf(const Camera& camera) {
  const Eigen::Matrix3d r = camera.view.block<3, 3>(0, 0);
  return -r.transpose() * camera.view.block<3, 1>(0, 3);
}

void BuildPresentationGeometry(const FrameSnapshot& frame, const Camera& camera,
                               const PresentationStyle& style, TriangleBatch& out) {
  AddPresentationGround(frame, camera, style, out);
  AddVehicleShadow(frame.target, style, out);
  AddVehicleShadow(frame.bullet, style, out);
  LitMesh mesh(out, style.lighting);
  AddVehicleMesh(frame.target, style.look, mesh);
  AddVehicleMesh(frame.bullet, style.look, mesh);
  AddDamageTrace(frame, style, mesh);
  AddContactForce(frame, style, mesh);
}

}  // namespace sideswipe::render
