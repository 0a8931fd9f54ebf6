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
  CornerTouch best{0, 0, std::numeric_limits<double>::infinity()};
  const PlanarBodyState* body[2] = {&bullet, &target};
  for (int v = 0; v < 2; ++v) {
    const PlanarBodyState& own = *body[v];
    const PlanarBodyState& other = *body[1 - v];
    const std::array<core::PlanarVector, 4> corners =
        InertialOutline(outlines[v], own.x_m, own.y_m, own.psi_rad);
    for (int i = 0; i < 4; ++i) {
      if (skip[v][i]) continue;
      // Body y is positive to the right: the struck left side (sigma +1) holds the corners with
      // y < 0.
      const bool on_struck_side = v == 1 && outlines[1].Corner(i).y * struck_sigma < 0.0;
      if (on_struck_side && !end_face.empty() &&
          NearestSide(outlines[0], other, corners[i]) == end_face) {
        continue;
      }
      const double clearance_m = Clearance_m(outlines[1 - v], other, corners[i]);
      if (clearance_m < best.clearance_m) best = {v, i, clearance_m};
    }
  }
  return best;
}

}  // namespace sideswipe::analytic
