// EDSMAC-style crush contact model: the second contact model of the planar dynamics (the paper's
// "EDSMAC simulations" comparison; public description in docs/smac-notes.md, cited
// below as "notes" with its section). Tires, integration and outputs stay the planar model's.
//
// Geometry (notes "Geometry / discretisation"): each vehicle's undamaged outline is described by
// radial RHO vectors from its CG, one every dpsi (EDSMAC default 2 deg, range 1-5 deg; rounded so
// that a whole number of rays closes the outline). The rays of one vehicle (SMAC's "V1", whose CG
// the interface sweep turns about; [smac] interface_rays = "target" or "bullet") sample the
// interface: along its ray i (direction u_i, undamaged length rho_i, outline point Q_i, outward
// outline normal n_i, outline width w_i) the combined overlap of the two undamaged outlines is
//   s_i = min(rho_i, lambda_out) - max(0, lambda_in)
// where [lambda_in, lambda_out] is the part of the ray's line inside the other vehicle's outline.
// Below, "target" stands for the sweeping vehicle and "bullet" for the other one.
//
// Force law (notes "Force law"): pressure = force per unit outline width, p = Kv*delta. Equal
// pressure on both structures in series (the closed form of EDSMAC's DELRHO/ALAMB iteration):
//   delta_t + delta_b = s,  p = p_t(delta_t) = p_b(delta_b);  fresh structures:
//   delta_t = s*Kb/(Kt+Kb),  delta_b = s*Kt/(Kt+Kb),  p = Kt*Kb*s/(Kt+Kb).
// The force of ray i acts at the crushed interface point P_i = Q_i - delta_t*u_i: normal
// -p*w_i*n_i on the target (normal to the local undamaged outline), and the friction
// mu*p*w_i*min(1, |v_slide|/ZETAV) along the outline tangent in the direction the bullet's material
// slides over the target's at P_i (notes "Friction", `frict = amu*(vtmvt/zetav)`); minus both on
// the bullet (Newton's third law at one point: linear and angular momentum conserved). Forces and
// moments are summed over the rays.
//
// Permanent crush (notes "Unloading / permanent crush"): each ray of each vehicle remembers its
// deepest crush delta_max. The restitution law e(d) = C0 - C1*d + C2*d^2 (d = delta_max), applied
// only while d < C1/(2*C2) (beyond: e = 0), re-extends the ray to
//   rho_restored = e*rho_orig + (1-e)*rho_crushed,  i.e. permanent crush c = (1 - e)*delta_max.
// Loading beyond delta_max follows p = Kv*delta (through the origin); between c and delta_max the
// ray unloads and reloads along the straight line from (c, 0) to (delta_max, Kv*delta_max); below
// c it carries nothing (the crushed outlines have parted). This is the step-size independent
// reading of EDSMAC's "re-extend at the end of each step": the memory (delta_max, hence c) is
// updated after every accepted integration step (Commit), the force is continuous in the state.
// The other vehicle's crush is remembered on its own rays: looked up by linear interpolation in
// its body-frame angle at the point where the sweeping ray enters it, stored on its nearest ray.
// Its two rays come from the edge the point lies on (analytic/outline_ray_index.h, no atan2);
// the weight, where a remembered crush needs it, from atan2 of the point.
#pragma once

#include <array>
#include <vector>

#include "analytic/contact_geometry.h"
#include "analytic/outline_ray_index.h"
#include "analytic/tire_axle.h"
#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::analytic {

/// EDSMAC restitution law e(d) = C0 - C1*d + C2*d^2 (notes "Unloading / permanent crush").
struct RestitutionLaw {
  double c0 = 0.0;         ///< [-]
  double c1_per_m = 0.0;   ///< [1/m]
  double c2_per_m2 = 0.0;  ///< [1/m^2]

  /// e at deepest crush `max_crush_m` [m], clamped to [0, 1]; 0 from d = C1/(2*C2) on.
  double Coefficient(double max_crush_m) const;
  /// Permanent crush (1 - e)*d after the re-extension [m].
  double PermanentCrush_m(double max_crush_m) const {
    return (1.0 - Coefficient(max_crush_m)) * max_crush_m;
  }
};

/// Crush stiffness and memory of one structure along one ray.
struct RayCrushLaw {
  double kv_N_per_m2 = 0.0;        ///< Kv: pressure per unit crush [N/m per m = N/m^2].
  double max_crush_m = 0.0;        ///< Deepest crush so far, delta_max [m].
  double permanent_crush_m = 0.0;  ///< Crush left after restitution, c [m].

  /// Pressure [N/m] at crush `crush_m` [m] (0 below c, reload line up to delta_max, Kv*delta on).
  double Pressure_N_per_m(double crush_m) const;
  /// Crush [m] at pressure `pressure_N_per_m` > 0: the inverse of Pressure_N_per_m.
  double Crush_m(double pressure_N_per_m) const;
};

/// Equal-pressure split of one ray's combined overlap between two structures in series.
struct RaySplit {
  double pressure_N_per_m = 0.0;  ///< Common pressure p [N/m] (0: the outlines have parted).
  double crush_a_m = 0.0;         ///< Crush of structure a [m].
  double crush_b_m = 0.0;         ///< Crush of structure b [m].
};

/// Solves delta_a + delta_b = `overlap_m`, p_a(delta_a) = p_b(delta_b) exactly (both laws are
/// piecewise linear). Fresh laws give p = Ka*Kb*s/(Ka+Kb).
RaySplit SolveRay(const RayCrushLaw& a, const RayCrushLaw& b, double overlap_m);

/// One RHO vector of an undamaged convex outline, body frame.
struct OutlineRay {
  double angle_rad = 0.0;         ///< Direction, clockwise from +x (x forward, y right) [rad].
  double ux = 1.0, uy = 0.0;      ///< Unit direction.
  double length_m = 0.0;          ///< Undamaged length rho [m].
  double qx_m = 0.0, qy_m = 0.0;  ///< Outline point Q = rho*u [m].
  double nx = 1.0, ny = 0.0;      ///< Outward normal of the outline face the ray ends on.
  /// Outline width the ray stands for: the outline's length between the half-angles to its
  /// neighbours, through a vertex between them [m].
  double width_m = 0.0;
};

/// `count` rays, one every 2*pi/count from +x, of the convex `polygon_m` (body frame, CG inside).
std::vector<OutlineRay> MakeOutlineRays(const std::vector<std::array<double, 2>>& polygon_m,
                                        int count);

/// What one loaded interface ray carries (for tests and the memory update).
struct SmacRayLoad {
  int target_ray = 0;             ///< Target ray (the sweeping one, or the nearest) [index].
  int bullet_ray = 0;             ///< Bullet ray (the sweeping one, or the nearest) [index].
  double overlap_m = 0.0;         ///< Combined overlap s [m].
  double pressure_N_per_m = 0.0;  ///< p [N/m].
  double target_crush_m = 0.0;    ///< delta_t [m].
  double bullet_crush_m = 0.0;    ///< delta_b [m].
  double px_m = 0.0, py_m = 0.0;  ///< Interface point P, target frame [m].
  double width_m = 0.0;           ///< Outline width of the sweeping ray [m].
  double fx_N = 0.0, fy_N = 0.0;  ///< Force on the target, target frame [N].
  double normal_N = 0.0;          ///< p*w [N].
  double slip_mps = 0.0;          ///< Bullet-over-target sliding speed along the tangent [m/s].
};

/// Sum over the rays at one instant.
struct SmacForces {
  BodyWrench on_target;        ///< Target frame, moment about the target CG.
  BodyWrench on_bullet;        ///< Bullet frame, moment about the bullet CG.
  int loaded_rays = 0;         ///< Rays carrying pressure.
  double normal_N = 0.0;       ///< Force on the target along the struck side's inward normal [N].
  double tangent_N = 0.0;      ///< Force on the target along its +x [N].
  double position_m = 0.0;     ///< Normal-force weighted target-frame x of the interface [m].
  double max_overlap_m = 0.0;  ///< Largest combined overlap of a loaded ray [m].
  double slip_mps = 0.0;       ///< Normal-force weighted sliding speed (0 when unloaded) [m/s].
  /// True when some sweeping ray's line meets the other vehicle near its outline; then
  /// `activation_m` = max over those rays of s_i - (c_t + c_b), positive iff a ray is loaded.
  bool has_measure = false;
  double activation_m = 0.0;
};

/// The crush contact between the bullet and the target of one run, with its crush memory.
class SmacContact {
 public:
  /// Builds both vehicles' rays from `scenario` (the [smac] values; the bullet's striking corner
  /// carries the corner offset of `geometry`). Throws core::InputError when [smac] is missing.
  SmacContact(const core::Scenario& scenario, const ContactPairGeometry& geometry);

  /// Forces of the current crush state at the given states (the memory is not changed). When
  /// `loads` is given it receives every loaded ray.
  SmacForces Evaluate(const PlanarBodyState& bullet, const PlanarBodyState& target,
                      const HeadingTrig& trig, std::vector<SmacRayLoad>* loads = nullptr) const;

  /// Updates the crush memory to the given states (after each accepted step).
  void Commit(const PlanarBodyState& bullet, const PlanarBodyState& target);

  /// Largest permanent crush on the target so far [m].
  double MaxTargetCrush_m() const { return max_target_crush_m_; }
  /// Profile of the target's struck side (rays ending on it), ordered by position.
  std::vector<core::CrushPoint> TargetSideProfile() const;
  /// Profile of the bullet's rays within kCornerProfileRadius_m of its striking corner.
  std::vector<core::CrushPoint> BulletCornerProfile() const;

  const std::vector<OutlineRay>& target_rays() const { return body_[1].rays; }
  const std::vector<OutlineRay>& bullet_rays() const { return body_[0].rays; }
  /// Memory of target ray `i`.
  RayCrushLaw TargetLaw(int i) const;
  /// Memory of bullet ray `j`.
  RayCrushLaw BulletLaw(int j) const;
  const core::SmacParams& params() const { return params_; }
  const RestitutionLaw& restitution() const { return restitution_; }

  /// Margin of the candidate rays [m].
  static constexpr double kCandidateMargin_m = 0.25;
  /// Commit finds the candidate rays again once the pose has drifted this far [m].
  static constexpr double kCandidateRefresh_m = 0.05;
  /// Bullet outline points this close to the striking corner form its profile [m].
  static constexpr double kCornerProfileRadius_m = 0.6;

 private:
  /// One vehicle's outline, rays and crush memory.
  struct Body {
    double kv_N_per_m2 = 0.0;
    std::vector<std::array<double, 2>> polygon_m;  ///< Undamaged outline, body frame [m].
    std::vector<std::array<double, 2>> normal;     ///< Outward normal of edge k (k -> k+1).
    std::vector<double> offset_m;                  ///< n_k . v_k [m].
    std::vector<OutlineRay> rays;
    EdgeRayIndex ray_index;             ///< Finds a point's rays from its edge.
    std::vector<double> max_m, perm_m;  ///< delta_max, c per ray [m].
    RayCrushLaw Law(int i) const { return {kv_N_per_m2, max_m[i], perm_m[i]}; }
    /// True when rays `ray`, `next` = ray + 1 and their outer neighbours remember no crush (then
    /// the law at any weight between them, or between one of them and its neighbour, is the
    /// fresh one).
    bool FreshAround(int ray, int next) const {
      const int n = static_cast<int>(max_m.size());
      return max_m[ray] == 0.0 && max_m[next] == 0.0 && max_m[ray == 0 ? n - 1 : ray - 1] == 0.0 &&
             max_m[next + 1 == n ? 0 : next + 1] == 0.0;
    }
    /// Law at `p`, interpolated in angle between its two rays.
    RayCrushLaw LawAt(const RayPosition& p) const {
      return {kv_N_per_m2, (1.0 - p.weight) * max_m[p.ray] + p.weight * max_m[p.next],
              (1.0 - p.weight) * perm_m[p.ray] + p.weight * perm_m[p.next]};
    }
  };

  /// The edges of `o` seen from another body's frame, in which o's CG is at (cx, cy) and o is
  /// turned by theta: normal N_k = R(theta) n_k and offset N_k.(c + R v_k) (at most 8 edges).
  struct EdgesInFrame {
    std::size_t count = 0;
    std::array<double, 8> nx{}, ny{}, off{};
  };
  static EdgesInFrame TransformEdges(const Body& o, double cos_theta, double sin_theta, double cx_m,
                                     double cy_m);

  /// The other vehicle's CG (cx, cy) and rotation (cos, sin of theta = psi_o - psi_a) in the
  /// sweeping vehicle's frame.
  struct RelativePose {
    double cx_m = 0.0, cy_m = 0.0;
    double cth = 1.0, sth = 0.0;
  };
  RelativePose PoseOf(const PlanarBodyState& bullet, const PlanarBodyState& target,
                      const HeadingTrig& trig) const;
  /// An upper bound of how far the other outline has moved against the sweeping rays since the
  /// candidates were found (translation plus rotation at the longest ray) [m]; infinite when
  /// there are none.
  double CandidateDrift_m(const RelativePose& pose) const;

  core::SmacParams params_;
  RestitutionLaw restitution_;
  double struck_sigma_ = 1.0;         ///< +1 left side struck, -1 right.
  std::array<double, 2> corner_m_{};  ///< Bullet striking corner, bullet frame [m].
  std::array<Body, 2> body_;          ///< [0] bullet, [1] target.
  int sweep_ = 1;                     ///< Vehicle whose rays sample the interface.
  /// Sweeping rays within kCandidateMargin_m of the other outline at the pose they were found at
  /// (a Commit); Evaluate sweeps only these while the pose has drifted less than the margin
  /// allows, all rays otherwise. Either way the same rays load, in the same order.
  std::vector<int> candidates_;
  RelativePose candidate_pose_;
  bool candidates_valid_ = false;
  double max_ray_m_ = 0.0;                 ///< Longest sweeping ray [m].
  std::vector<SmacRayLoad> commit_loads_;  ///< Scratch of Commit (no allocation per step).
  double max_target_crush_m_ = 0.0;
};

}  // namespace sideswipe::analytic
