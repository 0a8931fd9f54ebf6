// Vehicle bodies of the presentation view (see vehicle_mesh.h).
#include "render/vehicle_mesh.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sideswipe::render {
namespace {

using Eigen::Vector3d;

constexpr double kArchGap_m = 0.05;        ///< Wheel arch radius over the tire radius [m].
constexpr double kDetailOffset_m = 0.004;  ///< Lamps, seams, windows stand off their face [m].
constexpr int kWheelSegments = 18;

/// Stations along the body: uniform, plus dense around the arches and at the profile's kinks.
std::vector<double> Stations(const VehicleProfile& p) {
  std::vector<double> xs;
  const int uniform = 48;
  for (int i = 0; i <= uniform; ++i) xs.push_back(p.rear_x + p.length * i / uniform);
  for (double ax : p.arch_x) {
    for (int k = 0; k <= 16; ++k) xs.push_back(ax + p.arch_r * std::cos(M_PI * k / 16.0));
  }
  xs.push_back(p.x_ws);
  xs.push_back(p.x_rw);
  std::erase_if(xs, [&p](double x) { return x < p.rear_x || x > p.front_x; });
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return b - a < 1e-4; }),
           xs.end());
  return xs;
}

void AddLowerBody(const VehicleProfile& p, const BodyPose& pose, Rgb8 paint,
                  const VehicleLook& look, LitMesh& mesh) {
  const std::vector<double> xs = Stations(p);
  const double hw = p.half_w, ch = kChamfer_m;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    const double ta = p.Top(xa), tb = p.Top(xb), ba = p.Bottom(xa), bb = p.Bottom(xb);
    for (double side : {-1.0, 1.0}) {
      const double y = side * hw, yi = side * (hw - ch);
      mesh.Quad(pose.At(xa, y, ba), pose.At(xb, y, bb), pose.At(xb, y, tb - ch),
                pose.At(xa, y, ta - ch), paint, pose.Direction(0, side, 0));
      mesh.Quad(pose.At(xa, y, ta - ch), pose.At(xb, y, tb - ch), pose.At(xb, yi, tb),
                pose.At(xa, yi, ta), paint, pose.Direction(0, side, 1));
    }
    mesh.Quad(pose.At(xa, -hw + ch, ta), pose.At(xb, -hw + ch, tb), pose.At(xb, hw - ch, tb),
              pose.At(xa, hw - ch, ta), paint, pose.Direction(0, 0, 1));
    mesh.Quad(pose.At(xa, -hw, ba), pose.At(xb, -hw, bb), pose.At(xb, hw, bb), pose.At(xa, hw, ba),
              look.underside, pose.Direction(0, 0, -1));
  }
  // The two end faces, bevelled like the sides.
  for (double end : {1.0, -1.0}) {
    const double x = end > 0 ? p.front_x : p.rear_x;
    const double t = p.Top(x), b = p.Bottom(x);
    mesh.Polygon({pose.At(x, -hw, b), pose.At(x, hw, b), pose.At(x, hw, t - ch),
                  pose.At(x, hw - ch, t), pose.At(x, -hw + ch, t), pose.At(x, -hw, t - ch)},
                 paint, pose.Direction(end, 0, 0));
  }
}

/// A rectangle on an end face (x fixed), y in [y0, y1], height in [h0, h1]; lit or emissive.
void EndPatch(const BodyPose& pose, double x, double y0, double y1, double h0, double h1,
              Rgb8 color, bool emissive, double end, LitMesh& mesh) {
  const Vector3d a = pose.At(x, y0, h0), b = pose.At(x, y1, h0), c = pose.At(x, y1, h1),
                 d = pose.At(x, y0, h1);
  if (emissive) {
    mesh.Emissive(a, b, c, d, color);
  } else {
    mesh.Quad(a, b, c, d, color, pose.Direction(end, 0, 0));
  }
}

void AddEndDetails(const VehicleProfile& p, const BodyPose& pose, const VehicleLook& look,
                   LitMesh& mesh) {
  const double hw = p.half_w;
  // Front: bumper, grille, head lamps.
  const double xf = p.front_x + kDetailOffset_m;
  const double bf = p.Bottom(p.front_x), tf = p.Top(p.front_x);
  EndPatch(pose, xf, -hw + 0.02, hw - 0.02, bf, bf + 0.2, look.trim, false, 1, mesh);
  if (tf - 0.06 > bf + 0.24) {
    EndPatch(pose, xf, -0.3, 0.3, bf + 0.24, tf - 0.06, look.trim, false, 1, mesh);
  }
  for (double side : {-1.0, 1.0}) {
    const double y0 = side * (hw - 0.40), y1 = side * (hw - 0.08);
    EndPatch(pose, xf, std::min(y0, y1), std::max(y0, y1), tf - 0.16, tf - 0.05, look.head_lamp,
             true, 1, mesh);
  }
  // Rear: bumper, number plate, tail lamps.
  const double xr = p.rear_x - kDetailOffset_m;
  const double br = p.Bottom(p.rear_x), tr = p.Top(p.rear_x);
  EndPatch(pose, xr, -hw + 0.02, hw - 0.02, br, br + 0.2, look.trim, false, -1, mesh);
  EndPatch(pose, xr - 0.002, -0.26, 0.26, br + 0.22, br + 0.36, look.plate, false, -1, mesh);
  for (double side : {-1.0, 1.0}) {
    const double y0 = side * (hw - 0.36), y1 = side * (hw - 0.06);
    EndPatch(pose, xr, std::min(y0, y1), std::max(y0, y1), tr - 0.20, tr - 0.06, look.tail_lamp,
             true, -1, mesh);
  }
}

/// A two-box body's (SUV's) unpainted cladding: a dark band along the bottom of both sides that
/// follows the sill and the wheel arches, as on most SUVs and crossovers.
void AddCladding(const VehicleProfile& p, const BodyPose& pose, const VehicleLook& look,
                 LitMesh& mesh) {
  if (!p.two_box) return;
  constexpr double kBand_m = 0.12;
  const std::vector<double> xs = Stations(p);
  for (double side : {-1.0, 1.0}) {
    const double y = side * (p.half_w + kDetailOffset_m);
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const double xa = xs[i], xb = xs[i + 1];
      const double ba = p.Bottom(xa), bb = p.Bottom(xb);
      const double ta = std::min(ba + kBand_m, p.Top(xa) - kChamfer_m - 0.05);
      const double tb = std::min(bb + kBand_m, p.Top(xb) - kChamfer_m - 0.05);
      if (ta <= ba || tb <= bb) continue;
      mesh.Quad(pose.At(xa, y, ba), pose.At(xb, y, bb), pose.At(xb, y, tb), pose.At(xa, y, ta),
                look.trim, pose.Direction(0, side, 0));
    }
  }
}

/// Door seams on both sides: thin dark strips just off the side faces.
void AddDoorSeams(const VehicleProfile& p, const BodyPose& pose, const VehicleLook& look,
                  LitMesh& mesh) {
  const double seams[3] = {p.arch_x[0] - p.arch_r - 0.05, 0.5 * (p.x_rf + p.x_rr),
                           p.arch_x[1] + p.arch_r + 0.03};
  for (double side : {-1.0, 1.0}) {
    const double y = side * (p.half_w + kDetailOffset_m);
    for (double x : seams) {
      if (x <= p.rear_x || x >= p.front_x) continue;
      const double h0 = p.Bottom(x) + 0.04, h1 = p.Top(x) - kChamfer_m - 0.02;
      mesh.Quad(pose.At(x - 0.006, y, h0), pose.At(x + 0.006, y, h0), pose.At(x + 0.006, y, h1),
                pose.At(x - 0.006, y, h1), look.trim, pose.Direction(0, side, 0));
    }
  }
}

void AddGlasshouse(const VehicleProfile& p, const BodyPose& pose, Rgb8 paint,
                   const VehicleLook& look, LitMesh& mesh) {
  const double hb = p.half_w - 0.05;
  const double ht = p.half_w - (p.two_box ? 0.10 : 0.17);
  auto A = [&](double s) { return Vector3d(p.x_ws, s * hb, p.belt); };
  auto Bf = [&](double s) { return Vector3d(p.x_rf, s * ht, p.roof); };
  auto Br = [&](double s) { return Vector3d(p.x_rr, s * ht, p.roof); };
  auto C = [&](double s) { return Vector3d(p.x_rw, s * hb, p.belt); };
  auto at = [&pose](const Vector3d& b) { return pose.At(b.x(), b.y(), b.z()); };
  mesh.Quad(at(A(-1)), at(A(1)), at(Bf(1)), at(Bf(-1)), look.glass, pose.Direction(1, 0, 1));
  mesh.Quad(at(Bf(-1)), at(Bf(1)), at(Br(1)), at(Br(-1)), paint, pose.Direction(0, 0, 1));
  mesh.Quad(at(Br(-1)), at(Br(1)), at(C(1)), at(C(-1)), look.glass, pose.Direction(-1, 0, 1));
  for (double s : {-1.0, 1.0}) {
    const Vector3d out = pose.Direction(0, s, 0);
    mesh.Quad(at(A(s)), at(Bf(s)), at(Br(s)), at(C(s)), paint, out);
    // Side windows inside the pillars: (u, v) over the side face, u front to rear along its
    // bottom and top edges, v from the beltline to the roof.
    auto P = [&](double u, double v) {
      Vector3d q = (1 - v) * (A(s) + u * (C(s) - A(s))) + v * (Bf(s) + u * (Br(s) - Bf(s)));
      q.y() += s * kDetailOffset_m;
      return at(q);
    };
    std::vector<std::pair<double, double>> panes = {{0.04, 0.47}, {0.53, 0.92}};
    if (p.two_box) panes = {{0.04, 0.40}, {0.45, 0.72}, {0.77, 0.96}};
    for (const auto& pane : panes) {
      const double u0 = pane.first, u1 = pane.second;
      mesh.Quad(P(u0, 0.08), P(u1, 0.08), P(u1, 0.88), P(u0, 0.88), look.glass, out);
    }
  }
}

void AddWheels(const VehicleSnapshot& v, const VehicleLook& look, LitMesh& mesh) {
  const BodyPose pose(v, false);
  const double r = v.wheel_radius_m;
  for (const Point2& w : v.wheels_body_m) {
    const double side = w.y < 0 ? -1.0 : 1.0;
    const double y_out = w.y + side * 0.5 * v.wheel_width_m;
    const double y_in = w.y - side * 0.5 * v.wheel_width_m;
    const Vector3d out = pose.Direction(0, side, 0);
    for (int k = 0; k < kWheelSegments; ++k) {
      // Half a segment turned, so a corner of the polygon touches the ground.
      const double a0 = 2.0 * M_PI * (k + 0.5) / kWheelSegments;
      const double a1 = 2.0 * M_PI * (k + 1.5) / kWheelSegments;
      const double am = 0.5 * (a0 + a1);
      const double x0 = w.x + r * std::cos(a0), h0 = r + r * std::sin(a0);
      const double x1 = w.x + r * std::cos(a1), h1 = r + r * std::sin(a1);
      mesh.Quad(pose.At(x0, y_out, h0), pose.At(x1, y_out, h1), pose.At(x1, y_in, h1),
                pose.At(x0, y_in, h0), look.tire, pose.Direction(std::cos(am), 0, std::sin(am)));
      mesh.Polygon({pose.At(w.x, y_out, r), pose.At(x0, y_out, h0), pose.At(x1, y_out, h1)},
                   look.tire, out);
      constexpr double kHub = 0.6;
      const double yh = y_out + side * kDetailOffset_m;
      mesh.Polygon({pose.At(w.x, yh, r),
                    pose.At(w.x + kHub * r * std::cos(a0), yh, r + kHub * r * std::sin(a0)),
                    pose.At(w.x + kHub * r * std::cos(a1), yh, r + kHub * r * std::sin(a1))},
                   look.hub, out);
    }
  }
}

}  // namespace

VehicleProfile VehicleProfileOf(const VehicleSnapshot& v) {
  VehicleProfile p{};
  p.front_x = v.front_x_m;
  p.rear_x = v.rear_x_m;
  p.length = p.front_x - p.rear_x;
  p.half_w = 0.5 * v.width_m;
  p.sill = v.sill_height_m;
  p.belt = v.belt_height_m;
  p.roof = v.height_m;
  p.two_box = v.height_m > kTwoBoxHeight_m;
  const double f = p.front_x, r = p.rear_x, l = p.length;
  if (p.two_box) {
    p.x_ws = f - 0.26 * l, p.x_rf = f - 0.40 * l, p.x_rr = r + 0.04 * l, p.x_rw = r + 0.015 * l;
    p.nose_h = p.belt - 0.12, p.tail_h = p.belt;
  } else {
    p.x_ws = f - 0.33 * l, p.x_rf = f - 0.49 * l, p.x_rr = f - 0.76 * l, p.x_rw = f - 0.87 * l;
    p.nose_h = p.belt - 0.15, p.tail_h = p.belt - 0.05;
  }
  p.arch_x[0] = v.wheels_body_m[0].x;
  p.arch_x[1] = v.wheels_body_m[2].x;
  p.arch_r = v.wheel_radius_m + kArchGap_m;
  p.arch_h = v.wheel_radius_m;
  return p;
}

BodyPose::BodyPose(const VehicleSnapshot& v, bool with_attitude)
    : x_m_(v.x_m),
      y_m_(v.y_m),
      c_(std::cos(v.psi_rad)),
      s_(std::sin(v.psi_rad)),
      cr_(with_attitude ? std::cos(v.roll_rad) : 1.0),
      sr_(with_attitude ? std::sin(v.roll_rad) : 0.0),
      cp_(with_attitude ? std::cos(v.pitch_rad) : 1.0),
      sp_(with_attitude ? std::sin(v.pitch_rad) : 0.0),
      pivot_h_m_(v.cg_height_m),
      heave_m_(with_attitude ? v.heave_m : 0.0) {}

Eigen::Vector3d BodyPose::Direction(double dx, double dy, double dh) const {
  // Roll about body x (right side down positive), then pitch about body y (nose up positive).
  const double y1 = dy * cr_ + dh * sr_;
  const double h1 = -dy * sr_ + dh * cr_;
  const double x2 = dx * cp_ - h1 * sp_;
  const double h2 = dx * sp_ + h1 * cp_;
  return {c_ * x2 - s_ * y1, s_ * x2 + c_ * y1, -h2};
}

Eigen::Vector3d BodyPose::At(double bx, double by, double h) const {
  const Eigen::Vector3d d = Direction(bx, by, h - pivot_h_m_);
  return {x_m_ + d.x(), y_m_ + d.y(), d.z() - pivot_h_m_ - heave_m_};
}

void AddVehicleMesh(const VehicleSnapshot& v, const VehicleLook& look, LitMesh& mesh) {
  const VehicleProfile p = VehicleProfileOf(v);
  const BodyPose pose(v, true);
  AddLowerBody(p, pose, v.body_color, look, mesh);
  AddEndDetails(p, pose, look, mesh);
  AddDoorSeams(p, pose, look, mesh);
  AddCladding(p, pose, look, mesh);
  AddGlasshouse(p, pose, v.body_color, look, mesh);
  AddWheels(v, look, mesh);
}

}  // namespace sideswipe::render
