// Where a point of a convex outline lies among the outline's rays: the lookup of the crush model's
// memory on the other vehicle (analytic/smac_contact.h), whose crush law is interpolated linearly
// in ray angle at the point where a sweeping ray enters that vehicle.
//
// The rays are `count` directions from the CG, ray j at angle phi_j = j*dpsi, dpsi = 2*pi/count
// (analytic/smac_contact.h, MakeOutlineRays). A point at angle phi lies between rays j and j+1,
// j = floor(phi/dpsi), at weight w = phi/dpsi - j in [0, 1).
//
// By angle: phi = atan2(y, x) (RayPositionByAngle).
// By edge (EdgeRayIndex, no atan2): every point of edge k's line is p = d_k*n_k + tau*t_k, with
// n_k the outward unit normal, d_k = n_k.v_k > 0 the distance of the line from the CG and
// t_k = (-n_y, n_x) the tangent along which phi grows. Ray j meets that line at
// tau_j = d_k (t_k.u_j)/(n_k.u_j); tau_j grows with j, so a table over tau gives j. Between them,
//   tan(phi - phi_j) = d_k (tau - tau_j) / (d_k^2 + tau*tau_j) = z,  0 <= z < tan(dpsi),
// and phi - phi_j = atan(z) from its odd Taylor series to z^13 (truncation below z^15/15: under
// 1e-17 rad at the largest spacing, 5 deg). The same j and, to round-off, the same w as by angle.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace sideswipe::analytic {

/// A point's place among the rays: between ray `ray` and ray `next` = ray + 1 (mod count), at
/// `weight` [0, 1) of the way from the first to the second, in angle.
struct RayPosition {
  int ray = 0;          ///< Ray at or before the point [index].
  int next = 0;         ///< The ray after it [index].
  double weight = 0.0;  ///< (phi - phi_ray) / dpsi [-].
};

/// The two rays a point lies between and the nearer of them, without the weight.
struct RayBracket {
  int ray = 0;       ///< Ray at or before the point [index].
  int next = 0;      ///< The ray after it [index].
  int nearest = -1;  ///< `ray` or `next`, whichever is nearer in angle; -1 within 1e-9 of half.
};

/// The place of body-frame point (x_m, y_m) among `count` rays, from its angle atan2(y, x).
RayPosition RayPositionByAngle(double x_m, double y_m, int count);

/// Per edge of a convex outline, the rays that meet its line around it and a table over the
/// tangent coordinate that finds them (RayPosition without atan2).
class EdgeRayIndex {
 public:
  EdgeRayIndex() = default;
  /// The index of `polygon_m` (body frame, CG inside) with edge k -> k+1 of outward unit normal
  /// `normal[k]` and offset `offset_m[k]` = n_k.v_k [m], for `count` rays.
  EdgeRayIndex(const std::vector<std::array<double, 2>>& polygon_m,
               const std::vector<std::array<double, 2>>& normal,
               const std::vector<double>& offset_m, int count);

  /// The place of the point at tangent coordinate `tau_m` = t_k.p [m] on edge `edge`'s line;
  /// false when the edge has no table (then RayPositionByAngle gives it).
  bool Locate(std::size_t edge, double tau_m, RayPosition& out) const;
  /// Its two rays and the nearer one alone (no division, no series): that ray is the nearer by
  /// angle when the point's tau lies on its side of the tau of the half-way direction.
  bool Bracket(std::size_t edge, double tau_m, RayBracket& out) const;

  /// Largest ray spacing the series of atan(z) is exact to round-off for [rad] (5 deg).
  static constexpr double kMaxSpacing_rad = 5.0 * 3.14159265358979323846 / 180.0 * (1.0 + 1e-9);
  /// Most table cells of one edge; an edge needing more gets no table [-].
  static constexpr std::size_t kMaxCells = 4096;

 private:
  struct Edge {
    bool usable = false;
    double d_m = 0.0;             ///< d_k [m].
    double d2_m2 = 0.0;           ///< d_k^2 [m^2].
    std::vector<int> ray;         ///< Ray index of bracket entry i (consecutive mod count).
    std::vector<double> tau_m;    ///< tau of bracket entry i, ascending [m].
    std::vector<double> half_m;   ///< tau of the direction half-way from entry i to i + 1 [m].
    double tau0_m = 0.0;          ///< Start of the table [m].
    double cells_per_m = 0.0;     ///< Table cells per metre of tau [1/m].
    std::vector<int> cell_first;  ///< Last bracket entry with tau at or below the cell's start.
  };
  /// Bracket entry i of `e` holding `tau_m`, or -1.
  static int EntryOf(const Edge& e, double tau_m);

  std::vector<Edge> edges_;
  double per_rad_ = 0.0;  ///< 1/dpsi [1/rad].
};

}  // namespace sideswipe::analytic
