// Brach's planar impulse solution (see impulse_impact.h; docs/impulse-model.md).
#include "analytic/impulse_impact.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace sideswipe::analytic {
namespace {

using core::PlanarVector;

double Dot(const PlanarVector& a, const PlanarVector& b) { return a.x * b.x + a.y * b.y; }
PlanarVector Perp(const PlanarVector& r) { return {-r.y, r.x}; }  // J r
PlanarVector Minus(const PlanarVector& a, const PlanarVector& b) { return {a.x - b.x, a.y - b.y}; }

PlanarVector PointVelocity(const ImpulseBody& body, const PlanarVector& point_m) {
  const PlanarVector jr = Perp(Minus(point_m, body.cg_m));
  return {body.velocity_mps.x + body.yaw_rate_radps * jr.x,
          body.velocity_mps.y + body.yaw_rate_radps * jr.y};
}

/// `sign` +1: the target takes +P; -1: the bullet takes -P.
ImpulseVelocity After(const ImpulseBody& body, const PlanarVector& centre_m, const PlanarVector& p,
                      double sign) {
  const PlanarVector jr = Perp(Minus(centre_m, body.cg_m));
  return {{body.velocity_mps.x + sign * p.x / body.mass_kg,
           body.velocity_mps.y + sign * p.y / body.mass_kg},
          body.yaw_rate_radps + sign * Dot(jr, p) / body.yaw_inertia_kgm2};
}

ImpulseBody WithVelocity(ImpulseBody body, const ImpulseVelocity& v) {
  body.velocity_mps = v.velocity_mps;
  body.yaw_rate_radps = v.yaw_rate_radps;
  return body;
}

}  // namespace

PlanarVector RelativeVelocityAt(const ImpulseBody& bullet, const ImpulseBody& target,
                                const PlanarVector& centre_m) {
  return Minus(PointVelocity(target, centre_m), PointVelocity(bullet, centre_m));
}

double PlanarKineticEnergy_J(const ImpulseBody& body) {
  return 0.5 * body.mass_kg * Dot(body.velocity_mps, body.velocity_mps) +
         0.5 * body.yaw_inertia_kgm2 * body.yaw_rate_radps * body.yaw_rate_radps;
}

ImpulseSolution SolveImpulse(const ImpulseProblem& pr) {
  ImpulseSolution s;
  const double norm = std::hypot(pr.normal.x, pr.normal.y);
  const PlanarVector n{pr.normal.x / norm, pr.normal.y / norm};
  const PlanarVector t = Perp(n);
  s.tangent = t;
  // K in the (n, t) basis: K = (1/m1 + 1/m2) 1 + sum_i (J r_i)(J r_i)^T / I_i.
  const double inv_m = 1.0 / pr.bullet.mass_kg + 1.0 / pr.target.mass_kg;
  double k_nn = inv_m, k_nt = 0.0, k_tt = inv_m;
  for (const ImpulseBody* body : {&pr.bullet, &pr.target}) {
    const PlanarVector jr = Perp(Minus(pr.centre_m, body->cg_m));
    const double a_n = Dot(jr, n), a_t = Dot(jr, t);
    k_nn += a_n * a_n / body->yaw_inertia_kgm2;
    k_nt += a_n * a_t / body->yaw_inertia_kgm2;
    k_tt += a_t * a_t / body->yaw_inertia_kgm2;
  }
  const PlanarVector v = RelativeVelocityAt(pr.bullet, pr.target, pr.centre_m);
  const double vn = Dot(v, n), vt = Dot(v, t);
  s.normal_velocity_before_mps = vn;
  s.tangent_velocity_before_mps = vt;
  if (!(vn < 0.0)) {
    std::ostringstream msg;
    msg << "impulse model: the vehicles do not close at the impulse centre (normal relative "
           "velocity "
        << vn << " m/s, needs < 0)";
    throw core::ModelError(msg.str());
  }
  // Sticking: K (P_n, P_t) = (-(1 + e) v_n, -v_t).
  const double dvn = -(1.0 + pr.restitution) * vn, dvt = -vt;
  const double det = k_nn * k_tt - k_nt * k_nt;  // > 0: K is positive definite
  const double pn_stick = (k_tt * dvn - k_nt * dvt) / det;
  const double pt_stick = (k_nn * dvt - k_nt * dvn) / det;
  s.sticking_ratio = pt_stick / pn_stick;
  double pn = pn_stick, pt = pt_stick;
  s.sticks = true;
  if (pr.mode == ImpulseRatioMode::kSliding && std::abs(s.sticking_ratio) > pr.mu) {
    const double ratio = std::copysign(pr.mu, s.sticking_ratio);
    const double denominator = k_nn + k_nt * ratio;
    if (!(denominator > 0.0)) {
      throw core::ModelError(
          "impulse model: with the sliding impulse ratio the normal impulse would not be positive "
          "(Brach's ratio bound); lower impulse.mu or use ratio_mode = \"sticking\"");
    }
    pn = dvn / denominator;
    pt = ratio * pn;
    s.sticks = false;
  }
  if (!(pn > 0.0)) {
    throw core::ModelError("impulse model: the normal impulse is not positive (" +
                           std::to_string(pn) + " N s)");
  }
  s.normal_impulse_Ns = pn;
  s.tangent_impulse_Ns = pt;
  s.ratio = pt / pn;
  const PlanarVector p{pn * n.x + pt * t.x, pn * n.y + pt * t.y};
  s.bullet = After(pr.bullet, pr.centre_m, p, -1.0);
  s.target = After(pr.target, pr.centre_m, p, +1.0);
  const ImpulseBody bullet_after = WithVelocity(pr.bullet, s.bullet);
  const ImpulseBody target_after = WithVelocity(pr.target, s.target);
  const PlanarVector v_after = RelativeVelocityAt(bullet_after, target_after, pr.centre_m);
  s.normal_velocity_after_mps = Dot(v_after, n);
  s.tangent_velocity_after_mps = Dot(v_after, t);
  s.energy_loss_J = PlanarKineticEnergy_J(pr.bullet) + PlanarKineticEnergy_J(pr.target) -
                    PlanarKineticEnergy_J(bullet_after) - PlanarKineticEnergy_J(target_after);
  return s;
}

}  // namespace sideswipe::analytic
