// The vehicles' outlines and their corners' clearances (see outline_contact.h).
#include "analytic/outline_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sideswipe::analytic {

int NearestCorner(const VehicleOutline& outline, double x_m, double y_m) {
  int best = 0;
  double best_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const core::PlanarVector c = outline.Corner(i);
    const double d = std::hypot(c.x - x_m, c.y - y_m);
    if (d < best_m) {
      best_m = d;
      best = i;
    }
  }
  return best;
}

std::string CornerName(int index) {
  static const char* kNames[4] = {"right front", "left front", "left rear", "right rear"};
  return kNames[index];
}

std::array<core::PlanarVector, 4> InertialOutline(const VehicleOutline& outline, double x_m,
                                                  double y_m, double psi_rad) {
  std::array<core::PlanarVector, 4> c;
  for (int i = 0; i < 4; ++i) {
    const core::PlanarVector body = outline.Corner(i);
    const core::PlanarVector r = core::BodyToInertial(psi_rad, body.x, body.y);
    c[i] = {x_m + r.x, y_m + r.y};
  }
  return c;
}

double Penetration_m(const std::array<core::PlanarVector, 4>& a,
                     const std::array<core::PlanarVector, 4>& b) {
  double depth = std::numeric_limits<double>::infinity();
  for (const auto* box : {&a, &b}) {
    for (int e = 0; e < 2; ++e) {
      const double dx = (*box)[e + 1].x - (*box)[e].x, dy = (*box)[e + 1].y - (*box)[e].y;
      const double n = std::hypot(dx, dy);
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int k = 0; k < 2; ++k) {
        for (const core::PlanarVector& c : k == 0 ? a : b) {
          const double s = (c.x * dx + c.y * dy) / n;
          lo[k] = std::min(lo[k], s);
          hi[k] = std::max(hi[k], s);
        }
      }
      depth = std::min(depth, std::min(hi[0], hi[1]) - std::max(lo[0], lo[1]));
    }
  }
  return depth;
}

namespace {

/// The point in the body frame of `pose`, measured from the rectangle's centre, and the half
/// extents.
struct LocalPoint {
  double x_m, y_m, half_length_m, half_width_m;
};

LocalPoint Local(const VehicleOutline& o, const PlanarBodyState& pose,
                 const core::PlanarVector& p) {
  const core::PlanarVector body =
      core::InertialToBody(pose.psi_rad, p.x - pose.x_m, p.y - pose.y_m);
  const double centre_x_m = 0.5 * (o.front_x_m + o.rear_x_m);
  return {body.x - centre_x_m, body.y, 0.5 * (o.front_x_m - o.rear_x_m), o.half_width_m};
}

}  // namespace

double Clearance_m(const VehicleOutline& outline, const PlanarBodyState& pose,
                   const core::PlanarVector& point) {
  const LocalPoint l = Local(outline, pose, point);
  const double qx = std::abs(l.x_m) - l.half_length_m, qy = std::abs(l.y_m) - l.half_width_m;
  const double outside_m = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside_m + std::min(std::max(qx, qy), 0.0);
}

std::string NearestSide(const VehicleOutline& outline, const PlanarBodyState& pose,
                        const core::PlanarVector& point) {
  const LocalPoint l = Local(outline, pose, point);
  if (l.half_length_m - std::abs(l.x_m) < l.half_width_m - std::abs(l.y_m)) {
    return l.x_m > 0.0 ? "front" : "rear";
  }
  return l.y_m > 0.0 ? "right" : "left";
}

CornerTouch NearestCornerTouch(const std::array<VehicleOutline, 2>& outlines,
                               const PlanarBodyState& bullet, const PlanarBodyState& target,
                               const CornerMask& skip, const std::string& end_face,
                               double struck_sigma) {
  // Every evaluation of the planar model asks this: each heading's cosine and sine once, each
  // corner in the other's frame by one relative rotation (the same values as InertialOutline and
  // Clearance_m, without their 16 trigonometric calls).
  CornerTouch best{0, 0, std::numeric_limits<double>::infinity()};
  const PlanarBodyState* body[2] = {&bullet, &target};
  const double c[2] = {std::cos(bullet.psi_rad), std::cos(target.psi_rad)};
  const double s[2] = {std::sin(bullet.psi_rad), std::sin(target.psi_rad)};
  for (int v = 0; v < 2; ++v) {
    const int o = 1 - v;
    const PlanarBodyState& own = *body[v];
    const PlanarBodyState& other = *body[o];
    const VehicleOutline& them = outlines[o];
    // The other's frame: rotation by psi_own - psi_other, offset of the CGs.
    const double cr = c[v] * c[o] + s[v] * s[o], sr = s[v] * c[o] - c[v] * s[o];
    const double dx = own.x_m - other.x_m, dy = own.y_m - other.y_m;
    const double off_x = c[o] * dx + s[o] * dy, off_y = -s[o] * dx + c[o] * dy;
    const double centre_x_m = 0.5 * (them.front_x_m + them.rear_x_m);
    const double half_length_m = 0.5 * (them.front_x_m - them.rear_x_m);
    for (int i = 0; i < 4; ++i) {
      if (skip[v][i]) continue;
      const core::PlanarVector k = outlines[v].Corner(i);
      const double x = off_x + cr * k.x - sr * k.y - centre_x_m;
      const double y = off_y + sr * k.x + cr * k.y;
      const double qx = std::abs(x) - half_length_m, qy = std::abs(y) - them.half_width_m;
      // Body y is positive to the right: the struck left side (sigma +1) holds the corners with
      // y < 0. Such a corner facing the bullet's striking end is the first contact rounding it.
      if (v == 1 && !end_face.empty() && k.y * struck_sigma < 0.0) {
        const char* facing = qx > qy ? (x > 0.0 ? "front" : "rear") : "";
        if (end_face == facing) continue;
      }
      const double clearance_m =
          std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
      if (clearance_m < best.clearance_m) best = {v, i, clearance_m};
    }
  }
  return best;
}

}  // namespace sideswipe::analytic
