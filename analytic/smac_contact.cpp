// EDSMAC-style crush contact: see smac_contact.h for the model and its sources.
#include "analytic/smac_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.h"

namespace sideswipe::analytic {
namespace {

/// Target rays whose outline point lies this far outside the bullet are skipped [m]; the rest
/// give the re-contact measure (loaded rays always have their outline point inside the bullet).
constexpr double kNearOutline_m = 0.05;
/// Parallelism threshold of a ray against a bullet edge [-].
constexpr double kParallel = 1e-14;

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

std::vector<std::array<double, 2>> Rectangle(const core::VehicleParams& v) {
  const double f = v.FrontX_m(), r = v.RearX_m(), h = 0.5 * v.width_m;
  return {{f, h}, {f, -h}, {r, -h}, {r, h}};
}

/// Outward unit normals and offsets n.v of the edges k -> k+1 of a convex polygon around 0.
void EdgeNormals(const std::vector<std::array<double, 2>>& poly,
                 std::vector<std::array<double, 2>>& normal, std::vector<double>& offset) {
  const std::size_t n = poly.size();
  normal.resize(n);
  offset.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = poly[k];
    const auto& b = poly[(k + 1) % n];
    double nx = b[1] - a[1], ny = -(b[0] - a[0]);
    const double len = std::hypot(nx, ny);
    nx /= len;
    ny /= len;
    if (nx * a[0] + ny * a[1] < 0.0) {
      nx = -nx;
      ny = -ny;
    }
    normal[k] = {nx, ny};
    offset[k] = nx * a[0] + ny * a[1];
  }
}

int RayCount(double spacing_rad) {
  return std::max(3, static_cast<int>(std::lround(2.0 * std::numbers::pi / spacing_rad)));
}

}  // namespace

double RestitutionLaw::Coefficient(double d) const {
  if (c2_per_m2 > 0.0 && d >= c1_per_m / (2.0 * c2_per_m2)) return 0.0;
  return Clamp(c0 - c1_per_m * d + c2_per_m2 * d * d, 0.0, 1.0);
}

double RayCrushLaw::Pressure_N_per_m(double crush_m) const {
  if (crush_m >= max_crush_m) return kv_N_per_m2 * crush_m;
  if (crush_m <= permanent_crush_m) return 0.0;
  return kv_N_per_m2 * max_crush_m * (crush_m - permanent_crush_m) /
         (max_crush_m - permanent_crush_m);
}

double RayCrushLaw::Crush_m(double p) const {
  const double peak_N_per_m = kv_N_per_m2 * max_crush_m;
  if (max_crush_m > 0.0 && p < peak_N_per_m) {
    return permanent_crush_m + (max_crush_m - permanent_crush_m) * p / peak_N_per_m;
  }
  return p / kv_N_per_m2;
}

RaySplit SolveRay(const RayCrushLaw& a, const RayCrushLaw& b, double s) {
  RaySplit out;
  out.crush_a_m = a.permanent_crush_m;
  out.crush_b_m = b.permanent_crush_m;
  const double s0 = a.permanent_crush_m + b.permanent_crush_m;
  if (!(s > s0)) return out;
  // s(p) = delta_a(p) + delta_b(p) is piecewise linear and increasing, with breaks where each
  // structure's reload line meets its loading line.
  const double pa = a.kv_N_per_m2 * a.max_crush_m, pb = b.kv_N_per_m2 * b.max_crush_m;
  const double breaks[2] = {std::min(pa, pb), std::max(pa, pb)};
  double p_lo = 0.0, s_lo = s0;
  double p = -1.0;
  for (double p_hi : breaks) {
    if (!(p_hi > p_lo)) continue;
    const double s_hi = a.Crush_m(p_hi) + b.Crush_m(p_hi);
    if (s <= s_hi) {
      p = s_hi > s_lo ? p_lo + (p_hi - p_lo) * (s - s_lo) / (s_hi - s_lo) : p_hi;
      break;
    }
    p_lo = p_hi;
    s_lo = s_hi;
  }
  // Beyond every break both load along p = Kv*delta: the series-stiffness formula.
  if (p < 0.0) p = a.kv_N_per_m2 * b.kv_N_per_m2 * s / (a.kv_N_per_m2 + b.kv_N_per_m2);
  out.pressure_N_per_m = p;
  out.crush_a_m = a.Crush_m(p);
  out.crush_b_m = b.Crush_m(p);
  return out;
}

std::vector<OutlineRay> MakeOutlineRays(const std::vector<std::array<double, 2>>& polygon,
                                        int count) {
  std::vector<std::array<double, 2>> normal;
  std::vector<double> offset;
  EdgeNormals(polygon, normal, offset);
  std::vector<OutlineRay> rays(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    OutlineRay& ray = rays[k];
    ray.angle_rad = 2.0 * std::numbers::pi * k / count;
    ray.ux = std::cos(ray.angle_rad);
    ray.uy = std::sin(ray.angle_rad);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < normal.size(); ++e) {
      const double nu = normal[e][0] * ray.ux + normal[e][1] * ray.uy;
      if (nu <= kParallel) continue;
      const double t = offset[e] / nu;
      if (t < best) {
        best = t;
        ray.nx = normal[e][0];
        ray.ny = normal[e][1];
      }
    }
    ray.length_m = best;
    ray.qx_m = best * ray.ux;
    ray.qy_m = best * ray.uy;
  }
  // Width: the outline's length between the half-angles to the neighbouring rays, through the
  // polygon's vertex when one lies between (so the widths add up to the perimeter).
  auto point_at = [&](double angle, double& x, double& y) {
    const double ux = std::cos(angle), uy = std::sin(angle);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < normal.size(); ++e) {
      const double nu = normal[e][0] * ux + normal[e][1] * uy;
      if (nu > kParallel) best = std::min(best, offset[e] / nu);
    }
    x = best * ux;
    y = best * uy;
  };
  const double half = std::numbers::pi / count;
  for (int k = 0; k < count; ++k) {
    const double a0 = rays[k].angle_rad - half, a1 = rays[k].angle_rad + half;
    double x0, y0, x1, y1;
    point_at(a0, x0, y0);
    point_at(a1, x1, y1);
    double width = std::hypot(x1 - x0, y1 - y0);
    for (const auto& v : polygon) {
      const double dv =
          std::remainder(std::atan2(v[1], v[0]) - rays[k].angle_rad, 2.0 * std::numbers::pi);
      if (std::abs(dv) < half) {
        width = std::hypot(v[0] - x0, v[1] - y0) + std::hypot(x1 - v[0], y1 - v[1]);
      }
    }
    rays[k].width_m = width;
  }
  return rays;
}

SmacContact::SmacContact(const core::Scenario& sc, const ContactPairGeometry& g)
    : params_(sc.smac), struck_sigma_(g.sigma), corner_m_{g.corner_x_m, g.corner_y_m} {
  if (!params_.given) {
    throw core::InputError(
        (sc.source_file.empty() ? std::string("scene") : sc.source_file) + ": [smac]", "missing",
        "a [smac] section with the crush model's parameters (see "
        "data/tests/O3.toml)");
  }
  restitution_ = {params_.restitution_c0, params_.restitution_c1_per_m,
                  params_.restitution_c2_per_m2};
  sweep_ = params_.bullet_rays_sample_interface ? 0 : 1;
  // The bullet's undamaged outline: its rectangle with the striking corner moved by the corner
  // offset (the M-series extended corner).
  std::vector<std::array<double, 2>> bullet = Rectangle(sc.bullet);
  std::size_t nearest = 0;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < bullet.size(); ++k) {
    const double d = std::hypot(bullet[k][0] - g.corner_x_m, bullet[k][1] - g.corner_y_m);
    if (d < nearest_d) {
      nearest_d = d;
      nearest = k;
    }
  }
  bullet[nearest] = {g.corner_x_m, g.corner_y_m};
  const int count = RayCount(params_.ray_spacing_rad);
  body_[0].polygon_m = bullet;
  body_[0].kv_N_per_m2 = params_.bullet_kv_N_per_m2;
  body_[1].polygon_m = Rectangle(sc.target);
  body_[1].kv_N_per_m2 = params_.target_kv_N_per_m2;
  for (Body& b : body_) {
    EdgeNormals(b.polygon_m, b.normal, b.offset_m);
    b.rays = MakeOutlineRays(b.polygon_m, count);
    b.ray_index = EdgeRayIndex(b.polygon_m, b.normal, b.offset_m, count);
    b.max_m.assign(b.rays.size(), 0.0);
    b.perm_m.assign(b.rays.size(), 0.0);
  }
  for (const OutlineRay& r : body_[sweep_].rays) max_ray_m_ = std::max(max_ray_m_, r.length_m);
}

RayCrushLaw SmacContact::TargetLaw(int i) const { return body_[1].Law(i); }

RayCrushLaw SmacContact::BulletLaw(int j) const { return body_[0].Law(j); }

SmacContact::EdgesInFrame SmacContact::TransformEdges(const Body& o, double cth, double sth,
                                                      double cx, double cy) {
  EdgesInFrame e;
  e.count = std::min<std::size_t>(o.normal.size(), e.nx.size());
  for (std::size_t k = 0; k < e.count; ++k) {
    e.nx[k] = cth * o.normal[k][0] - sth * o.normal[k][1];
    e.ny[k] = sth * o.normal[k][0] + cth * o.normal[k][1];
    e.off[k] = o.offset_m[k] + e.nx[k] * cx + e.ny[k] * cy;
  }
  return e;
}

SmacContact::RelativePose SmacContact::PoseOf(const PlanarBodyState& bullet,
                                              const PlanarBodyState& target,
                                              const HeadingTrig& trig) const {
  const bool target_sweeps = sweep_ == 1;
  const PlanarBodyState& sa = target_sweeps ? target : bullet;
  const PlanarBodyState& so = target_sweeps ? bullet : target;
  const double ca = target_sweeps ? trig.cos_target : trig.cos_bullet;
  const double sa_ = target_sweeps ? trig.sin_target : trig.sin_bullet;
  const double co = target_sweeps ? trig.cos_bullet : trig.cos_target;
  const double so_ = target_sweeps ? trig.sin_bullet : trig.sin_target;
  // The other CG c and rotation R(theta), theta = psi_o - psi_a, in a's frame.
  const double dx = so.x_m - sa.x_m, dy = so.y_m - sa.y_m;
  return {ca * dx + sa_ * dy, -sa_ * dx + ca * dy, co * ca + so_ * sa_, so_ * ca - co * sa_};
}

double SmacContact::CandidateDrift_m(const RelativePose& p) const {
  if (!candidates_valid_) return std::numeric_limits<double>::infinity();
  const RelativePose& q = candidate_pose_;
  // Rotation since: sin and cos of theta - theta_q; |angle| <= (pi/3)|sin| while |sin| <= 1/2
  // and cos > 0 (asin(x)/x grows to pi/3 at x = 1/2).
  const double sin_d = p.sth * q.cth - p.cth * q.sth, cos_d = p.cth * q.cth + p.sth * q.sth;
  if (!(cos_d > 0.0 && std::abs(sin_d) <= 0.5)) return std::numeric_limits<double>::infinity();
  const double dx = p.cx_m - q.cx_m, dy = p.cy_m - q.cy_m;
  return std::sqrt(dx * dx + dy * dy) +
         std::numbers::pi / 3.0 * std::abs(sin_d) *
             (max_ray_m_ + std::sqrt(p.cx_m * p.cx_m + p.cy_m * p.cy_m));
}

SmacForces SmacContact::Evaluate(const PlanarBodyState& bullet, const PlanarBodyState& target,
                                 const HeadingTrig& trig, std::vector<SmacRayLoad>* loads) const {
  SmacForces out;
  if (loads) loads->clear();
  // Sweeping vehicle "a" (its rays, its frame) and the other one "o".
  const bool target_sweeps = sweep_ == 1;
  const Body& a = body_[sweep_];
  const Body& o = body_[1 - sweep_];
  const PlanarBodyState& sa = target_sweeps ? target : bullet;
  const PlanarBodyState& so = target_sweeps ? bullet : target;
  const RelativePose pose = PoseOf(bullet, target, trig);
  const double cx = pose.cx_m, cy = pose.cy_m, cth = pose.cth, sth = pose.sth;
  // The other's edges in a's frame: normal N = R n, offset N.(c + R v) = n.v + N.c.
  const EdgesInFrame e = TransformEdges(o, cth, sth, cx, cy);
  const std::size_t edges = e.count;
  const auto& nx = e.nx;
  const auto& ny = e.ny;
  const auto& off = e.off;
  // The other's CG velocity in a's frame, R(theta) (u_o, v_o).
  const double vox = cth * so.u_mps - sth * so.v_mps;
  const double voy = sth * so.u_mps + cth * so.v_mps;
  const double mu = params_.mu, zetav = params_.zetav_mps;
  double fx = 0.0, fy = 0.0, mz_a = 0.0, mz_o = 0.0, fn_sum = 0.0, x_sum = 0.0, slip_sum = 0.0;
  double activation = -std::numeric_limits<double>::infinity();
  // Candidate rays suffice while the other outline has moved (translation plus rotation at the
  // longest ray) by less than the candidate margin minus the near margin since they were found.
  const bool use_candidates = CandidateDrift_m(pose) < kCandidateMargin_m - kNearOutline_m;
  const std::size_t count = use_candidates ? candidates_.size() : a.rays.size();

  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t i = use_candidates ? static_cast<std::size_t>(candidates_[c]) : c;
    const OutlineRay& ray = a.rays[i];
    bool near = true;
    for (std::size_t k = 0; k < edges && near; ++k) {
      near = nx[k] * ray.qx_m + ny[k] * ray.qy_m - off[k] <= kNearOutline_m;
    }
    if (!near) continue;
    // The part [lin, lout] of the ray's line lambda*u inside the other: N.(lambda u) <= off.
    double lin = -std::numeric_limits<double>::infinity();
    double lout = std::numeric_limits<double>::infinity();
    bool meets = true;
    std::size_t entry_edge = 0, exit_edge = 0;
    for (std::size_t k = 0; k < edges; ++k) {
      const double nu = nx[k] * ray.ux + ny[k] * ray.uy;
      if (std::abs(nu) < kParallel) {
        if (off[k] < 0.0) meets = false;
        continue;
      }
      const double t = off[k] / nu;
      if (nu > 0.0) {
        if (t < lout) {
          lout = t;
          exit_edge = k;
        }
      } else if (t > lin) {
        lin = t;
        entry_edge = k;
      }
    }
    if (!meets || !(lin < lout)) continue;
    const double s = std::min(ray.length_m, lout) - std::max(0.0, lin);
    const RayCrushLaw law_a = a.Law(static_cast<int>(i));
    out.has_measure = true;
    // A ray whose own permanent crush takes up its overlap carries nothing, whatever the other's
    // memory, and its activation term (at most s - c_a) cannot raise the largest one found.
    if (s <= law_a.permanent_crush_m && s - law_a.permanent_crush_m <= activation) continue;
    // The other's outline point on this line: where the line enters it (leaves it, when the line
    // starts inside). Its rays come from that edge (outline_ray_index.h): the tangent coordinate
    // t_k.(P - c), t_k = (-N_y, N_x). Where they and their neighbours remember no crush, the
    // interpolated law is the fresh one at any weight; else (and for a weight too near 1/2 to pick
    // the nearest ray) the weight is the angle's own, atan2, as the model defines it.
    const bool at_entry = lin > 0.0;
    const double lb = at_entry ? lin : lout;
    const std::size_t edge = at_entry ? entry_edge : exit_edge;
    const double ex = lb * ray.ux - cx, ey = lb * ray.uy - cy;
    RayPosition at;
    RayBracket bracket;
    int other_ray = 0;
    if (o.ray_index.Bracket(edge, -ny[edge] * ex + nx[edge] * ey, bracket) &&
        bracket.nearest >= 0 && o.FreshAround(bracket.ray, bracket.next)) {
      at = {bracket.ray, bracket.next, 0.0};  // fresh: any weight gives the same law
      other_ray = bracket.nearest;
    } else {
      at = RayPositionByAngle(cth * ex + sth * ey, -sth * ex + cth * ey,
                              static_cast<int>(o.rays.size()));
      other_ray = at.weight < 0.5 ? at.ray : at.next;
    }
    const RayCrushLaw law_o = o.LawAt(at);
    activation = std::max(activation, s - law_a.permanent_crush_m - law_o.permanent_crush_m);
    const RaySplit split = SolveRay(law_a, law_o, s);
    if (!(split.pressure_N_per_m > 0.0)) continue;

    const double px = ray.qx_m - split.crush_a_m * ray.ux;
    const double py = ray.qy_m - split.crush_a_m * ray.uy;
    const double fn = split.pressure_N_per_m * ray.width_m;
    // Direction: normal to the target's (struck) outline: the ray's own face when the target
    // sweeps, else the target face the line enters by (a's outward normal n = -N).
    const double rnx = target_sweeps ? ray.nx : -nx[entry_edge];
    const double rny = target_sweeps ? ray.ny : -ny[entry_edge];
    const double tx = -rny, ty = rnx;  // outline tangent
    // Material velocities at P, a's frame: other V_o + r_o J (P - c), own V_a + r_a J P.
    const double rel_x = (vox - so.r_radps * (py - cy)) - (sa.u_mps - sa.r_radps * py);
    const double rel_y = (voy + so.r_radps * (px - cx)) - (sa.v_mps + sa.r_radps * px);
    const double slip = rel_x * tx + rel_y * ty;
    const double ft = mu * fn * Clamp(slip / zetav, -1.0, 1.0);
    const double fxi = -fn * rnx + ft * tx;
    const double fyi = -fn * rny + ft * ty;
    fx += fxi;
    fy += fyi;
    mz_a += px * fyi - py * fxi;
    mz_o -= (px - cx) * fyi - (py - cy) * fxi;
    // Force on the target and the interface point in the target frame.
    double ftx = fxi, fty = fyi, ptx = px, pty = py;
    if (!target_sweeps) {
      ftx = -(cth * fxi + sth * fyi);
      fty = -(-sth * fxi + cth * fyi);
      const double qx = px - cx, qy = py - cy;
      ptx = cth * qx + sth * qy;
      pty = -sth * qx + cth * qy;
    }
    fn_sum += fn;
    x_sum += fn * ptx;
    slip_sum += fn * slip;
    ++out.loaded_rays;
    out.max_overlap_m = std::max(out.max_overlap_m, s);
    if (loads) {
      SmacRayLoad load;
      load.target_ray = target_sweeps ? static_cast<int>(i) : other_ray;
      load.bullet_ray = target_sweeps ? other_ray : static_cast<int>(i);
      load.overlap_m = s;
      load.pressure_N_per_m = split.pressure_N_per_m;
      load.target_crush_m = target_sweeps ? split.crush_a_m : split.crush_b_m;
      load.bullet_crush_m = target_sweeps ? split.crush_b_m : split.crush_a_m;
      load.px_m = ptx;
      load.py_m = pty;
      load.width_m = ray.width_m;
      load.fx_N = ftx;
      load.fy_N = fty;
      load.normal_N = fn;
      load.slip_mps = slip;
      loads->push_back(load);
    }
  }
  out.activation_m = out.has_measure ? activation : 0.0;
  // On a (a's frame) and on o: -F rotated into o's frame, R(theta)^T (-F).
  const BodyWrench on_a{fx, fy, mz_a};
  const BodyWrench on_o{-(cth * fx + sth * fy), -(-sth * fx + cth * fy), mz_o};
  out.on_target = target_sweeps ? on_a : on_o;
  out.on_bullet = target_sweeps ? on_o : on_a;
  out.normal_N = struck_sigma_ * out.on_target.fy_N;
  out.tangent_N = out.on_target.fx_N;
  if (fn_sum > 0.0) {
    out.position_m = x_sum / fn_sum;
    out.slip_mps = slip_sum / fn_sum;
  }
  return out;
}

void SmacContact::Commit(const PlanarBodyState& bullet, const PlanarBodyState& target) {
  std::vector<SmacRayLoad>& loads = commit_loads_;
  const HeadingTrig trig = HeadingTrig::Of(bullet.psi_rad, target.psi_rad);
  Evaluate(bullet, target, trig, &loads);
  // Find the candidate rays again once the pose has drifted by kCandidateRefresh_m: until then
  // the set found last still holds every ray within kCandidateMargin_m - kCandidateRefresh_m.
  const RelativePose pose = PoseOf(bullet, target, trig);
  if (!(CandidateDrift_m(pose) < kCandidateRefresh_m)) {
    const Body& a = body_[sweep_];
    const EdgesInFrame e =
        TransformEdges(body_[1 - sweep_], pose.cth, pose.sth, pose.cx_m, pose.cy_m);
    candidates_.clear();
    for (std::size_t i = 0; i < a.rays.size(); ++i) {
      bool near = true;
      for (std::size_t k = 0; k < e.count && near; ++k) {
        near = e.nx[k] * a.rays[i].qx_m + e.ny[k] * a.rays[i].qy_m - e.off[k] <= kCandidateMargin_m;
      }
      if (near) candidates_.push_back(static_cast<int>(i));
    }
    candidate_pose_ = pose;
    candidates_valid_ = true;
  }
  for (const SmacRayLoad& load : loads) {
    for (int v = 0; v < 2; ++v) {
      Body& b = body_[v];
      const int i = v == 1 ? load.target_ray : load.bullet_ray;
      const double crush = v == 1 ? load.target_crush_m : load.bullet_crush_m;
      if (crush > b.max_m[i]) {
        b.max_m[i] = crush;
        b.perm_m[i] = restitution_.PermanentCrush_m(crush);
        if (v == 1) max_target_crush_m_ = std::max(max_target_crush_m_, b.perm_m[i]);
      }
    }
  }
}

std::vector<core::CrushPoint> SmacContact::TargetSideProfile() const {
  std::vector<core::CrushPoint> out;
  const Body& t = body_[1];
  for (std::size_t i = 0; i < t.rays.size(); ++i) {
    const OutlineRay& r = t.rays[i];
    // Outward normal of the struck side: (0, -sigma).
    if (std::abs(r.nx) > 1e-9 || std::abs(r.ny + struck_sigma_) > 1e-9) continue;
    out.push_back({r.angle_rad, r.qx_m, r.qy_m, r.qx_m, r.width_m, t.perm_m[i], t.max_m[i]});
  }
  std::sort(out.begin(), out.end(), [](const core::CrushPoint& a, const core::CrushPoint& b) {
    return a.position_m < b.position_m;
  });
  return out;
}

std::vector<core::CrushPoint> SmacContact::BulletCornerProfile() const {
  std::vector<core::CrushPoint> out;
  const Body& b = body_[0];
  for (std::size_t j = 0; j < b.rays.size(); ++j) {
    const OutlineRay& r = b.rays[j];
    const double d = std::hypot(r.qx_m - corner_m_[0], r.qy_m - corner_m_[1]);
    if (d > kCornerProfileRadius_m) continue;
    const bool on_end = std::abs(r.nx) > std::abs(r.ny);
    out.push_back(
        {r.angle_rad, r.qx_m, r.qy_m, on_end ? d : -d, r.width_m, b.perm_m[j], b.max_m[j]});
  }
  std::sort(out.begin(), out.end(), [](const core::CrushPoint& a, const core::CrushPoint& b) {
    return a.position_m < b.position_m;
  });
  return out;
}

}  // namespace sideswipe::analytic
