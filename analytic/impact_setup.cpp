// Vehicle placement at first contact: see impact_setup.h.
#include "analytic/impact_setup.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.h"

namespace sideswipe::analytic {

ImpactSetup PlaceVehicles(const core::Scenario& sc) {
  const core::ImpactConfig& im = sc.impact;
  ImpactSetup out;
  ContactPairGeometry& g = out.geometry;
  g.sigma = im.struck_side == core::StruckSide::kLeft ? 1.0 : -1.0;
  g.half_width_m = 0.5 * sc.target.width_m;
  g.side_front_x_m = sc.target.FrontX_m();
  g.side_rear_x_m = sc.target.RearX_m();
  const std::string where = sc.source_file.empty() ? "scene" : sc.source_file;
  if (!(im.contact_point_x_m > g.side_rear_x_m && im.contact_point_x_m < g.side_front_x_m)) {
    std::ostringstream expected;
    expected << "a point on the target's side, between " << g.side_rear_x_m << " and "
             << g.side_front_x_m << " m (target-frame x, CG = 0)";
    throw core::InputError(where + ": impact.contact_point_x_m",
                           std::to_string(im.contact_point_x_m) + " m", expected.str());
  }

  // Travel direction: toward the struck side, at the approach angle from the target's +x.
  const double travel_rad = g.sigma * im.approach_angle_rad;
  const bool rear = im.bullet_corner == core::StrikingEnd::kRear;
  double heading_rad = rear ? travel_rad + std::numbers::pi : travel_rad;
  heading_rad = std::remainder(heading_rad, 2.0 * std::numbers::pi);
  const double ch = std::cos(heading_rad), sh = std::sin(heading_rad);

  // Striking corner: of the two corners of the striking end, the one furthest toward the target
  // (largest component along the inward normal (0, sigma)).
  const double end_x_m = rear ? sc.bullet.RearX_m() : sc.bullet.FrontX_m();
  const double half_w_m = 0.5 * sc.bullet.width_m;
  double corner_y_m = half_w_m;
  if (g.sigma * (sh * end_x_m + ch * half_w_m) < g.sigma * (sh * end_x_m - ch * half_w_m)) {
    corner_y_m = -half_w_m;
  }
  const double outward_x = rear ? -1.0 : 1.0;
  const double outboard_y = corner_y_m > 0.0 ? 1.0 : -1.0;
  g.corner_x_m = end_x_m + outward_x * sc.bullet_corner_offset_m[0];
  g.corner_y_m = corner_y_m + outboard_y * sc.bullet_corner_offset_m[1];

  out.target = {0.0, 0.0, 0.0, im.target_speed_mps, 0.0, 0.0};
  const double contact_y_m = -g.sigma * g.half_width_m;
  out.bullet.psi_rad = heading_rad;
  out.bullet.x_m = im.contact_point_x_m - (ch * g.corner_x_m - sh * g.corner_y_m);
  out.bullet.y_m = contact_y_m - (sh * g.corner_x_m + ch * g.corner_y_m);
  out.bullet.u_mps = rear ? -im.approach_speed_mps : im.approach_speed_mps;

  // The corner must close on the side: relative normal velocity into the target.
  const ContactKinematics kin = ComputeContactKinematics(g, out.bullet, out.target);
  if (!(kin.overlap_rate_mps > 0.0)) {
    std::ostringstream value;
    value << "closing speed " << kin.overlap_rate_mps << " m/s (approach angle "
          << im.approach_angle_rad * 180.0 / std::numbers::pi << " deg, bullet "
          << im.approach_speed_mps << " m/s, target " << im.target_speed_mps << " m/s)";
    throw core::InputError(where + ": impact", value.str(),
                           "a configuration whose striking corner moves into the target's side "
                           "(it never reaches the side)");
  }
  return out;
}

}  // namespace sideswipe::analytic
