// Verifies the EDSMAC-style crush contact (analytic/smac_contact) at prescribed poses: the force of
// one ray is the series-stiffness pressure times the ray's width, an unloaded ray keeps the
// permanent crush of the restitution law, mirrored overlaps give mirrored forces, the work done on
// the crush is never negative, and equal stiffnesses share the overlap equally.
#include "analytic/smac_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analytic/impact_setup.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using sideswipe::testing::LoadTest;

/// Relative tolerance of closed-form comparisons (a few rounding steps of doubles).
constexpr double kRelTol = 1e-12;
/// Penetration small enough that one interface ray carries the contact [m].
constexpr double kOneRayDepth_m = 0.004;

/// O3 at first contact with the bullet pushed `depth_m` into the struck side and both at rest.
struct Pose {
  core::Scenario scenario;
  ImpactSetup setup;
};

Pose PoseOf(const std::vector<std::string>& set) {
  Pose p{LoadTest("O3", set), {}};
  p.setup = PlaceVehicles(p.scenario);
  p.setup.bullet.u_mps = 0.0;
  return p;
}

PlanarBodyState Pushed(const Pose& p, double depth_m) {
  PlanarBodyState b = p.setup.bullet;
  b.y_m += p.setup.geometry.sigma * depth_m;  // along the side's inward normal (0, sigma)
  return b;
}

SmacForces Eval(const SmacContact& c, const PlanarBodyState& b, const PlanarBodyState& t,
                std::vector<SmacRayLoad>* loads = nullptr) {
  return c.Evaluate(b, t, HeadingTrig::Of(b.psi_rad, t.psi_rad), loads);
}

TEST(SmacRay, FreshRayFollowsTheSeriesStiffnessFormula) {
  const RayCrushLaw a{93.4 * 6894.757, 0.0, 0.0}, b{97.5 * 6894.757, 0.0, 0.0};
  const double s = 0.03;
  const RaySplit split = SolveRay(a, b, s);
  const double expected = a.kv_N_per_m2 * b.kv_N_per_m2 * s / (a.kv_N_per_m2 + b.kv_N_per_m2);
  EXPECT_NEAR(split.pressure_N_per_m, expected, kRelTol * expected);
  EXPECT_NEAR(split.crush_a_m, s * b.kv_N_per_m2 / (a.kv_N_per_m2 + b.kv_N_per_m2), kRelTol);
  EXPECT_NEAR(split.crush_a_m + split.crush_b_m, s, kRelTol);
}

TEST(SmacRay, ForceAlongOneRayIsThePressureTimesItsWidth) {
  for (const char* sweep : {"target", "bullet"}) {
    const Pose p = PoseOf({std::string("smac.interface_rays=\"") + sweep + "\""});
    const SmacContact contact(p.scenario, p.setup.geometry);
    // The first penetration (0.5 mm steps) at which a ray is loaded loads exactly one.
    std::vector<SmacRayLoad> loads;
    SmacForces f;
    for (double depth_m = 0.0005; depth_m < 0.05 && f.loaded_rays == 0; depth_m += 0.0005) {
      f = Eval(contact, Pushed(p, depth_m), p.setup.target, &loads);
    }
    ASSERT_EQ(f.loaded_rays, 1) << sweep;
    const SmacRayLoad& l = loads.front();
    const double kt = p.scenario.smac.target_kv_N_per_m2, kb = p.scenario.smac.bullet_kv_N_per_m2;
    const double p_series = kt * kb * l.overlap_m / (kt + kb);
    EXPECT_NEAR(l.pressure_N_per_m, p_series, kRelTol * p_series) << sweep;
    // At rest there is no friction: the whole force is the normal p*w, on the target's side.
    EXPECT_NEAR(std::hypot(f.on_target.fx_N, f.on_target.fy_N), p_series * l.width_m,
                1e-9 * p_series * l.width_m)
        << sweep;
    EXPECT_GT(f.normal_N, 0.0) << sweep;
  }
}

TEST(SmacRay, EqualStiffnessesShareTheOverlapEqually) {
  const RayCrushLaw a{90.0 * 6894.757, 0.0, 0.0};
  const RaySplit split = SolveRay(a, a, 0.05);
  EXPECT_NEAR(split.crush_a_m, 0.025, kRelTol);
  EXPECT_NEAR(split.crush_b_m, 0.025, kRelTol);
  // The same in the swept contact: every loaded ray splits its overlap in halves.
  const Pose p = PoseOf({"smac.bullet_kv_lbf_per_in2=95", "smac.target_kv_lbf_per_in2=95"});
  const SmacContact contact(p.scenario, p.setup.geometry);
  std::vector<SmacRayLoad> loads;
  Eval(contact, Pushed(p, 0.03), p.setup.target, &loads);
  ASSERT_FALSE(loads.empty());
  for (const SmacRayLoad& l : loads) {
    EXPECT_NEAR(l.target_crush_m, 0.5 * l.overlap_m, 1e-12);
    EXPECT_NEAR(l.bullet_crush_m, 0.5 * l.overlap_m, 1e-12);
  }
}

TEST(SmacCrush, UnloadedRayKeepsThePermanentCrushOfTheRestitutionLaw) {
  Pose p = PoseOf({"smac.interface_rays=\"target\""});
  SmacContact contact(p.scenario, p.setup.geometry);
  std::vector<SmacRayLoad> loads;
  const PlanarBodyState in = Pushed(p, kOneRayDepth_m);
  Eval(contact, in, p.setup.target, &loads);
  ASSERT_EQ(loads.size(), 1u);
  const int ray = loads.front().target_ray;
  const double crush_m = loads.front().target_crush_m;
  contact.Commit(in, p.setup.target);
  // Pulled back out, committed again and again: the ray keeps (1 - e(d))*d.
  const PlanarBodyState out = Pushed(p, -0.01);
  for (int i = 0; i < 5; ++i) contact.Commit(out, p.setup.target);
  EXPECT_EQ(Eval(contact, out, p.setup.target).loaded_rays, 0);
  const RayCrushLaw law = contact.TargetLaw(ray);
  const RestitutionLaw& e = contact.restitution();
  const double d_in = crush_m / 0.0254;
  const double e_expected = p.scenario.smac.restitution_c0 -
                            p.scenario.smac.restitution_c1_per_m * 0.0254 * d_in +
                            p.scenario.smac.restitution_c2_per_m2 * 0.0254 * 0.0254 * d_in * d_in;
  EXPECT_NEAR(e.Coefficient(crush_m), e_expected, 1e-12);
  EXPECT_NEAR(law.max_crush_m, crush_m, 1e-15);
  EXPECT_NEAR(law.permanent_crush_m, (1.0 - e_expected) * crush_m, 1e-15);
  EXPECT_NEAR(contact.MaxTargetCrush_m(), law.permanent_crush_m, 1e-15);
  // Beyond the parabola's vertex there is no restitution.
  const double vertex_m = e.c1_per_m / (2.0 * e.c2_per_m2);
  EXPECT_EQ(e.PermanentCrush_m(1.01 * vertex_m), 1.01 * vertex_m);
}

TEST(SmacCrush, MirroredOverlapGivesMirroredForces) {
  const Pose left = PoseOf({});
  const Pose right = PoseOf({"impact.struck_side=\"right\""});
  const SmacContact cl(left.scenario, left.setup.geometry);
  const SmacContact cr(right.scenario, right.setup.geometry);
  for (double depth_m : {0.01, 0.03, 0.06}) {
    PlanarBodyState bl = Pushed(left, depth_m), br = Pushed(right, depth_m);
    bl.u_mps = br.u_mps = 1.2;  // sliding, so that friction enters
    bl.r_radps = 0.05;
    br.r_radps = -0.05;
    const SmacForces fl = Eval(cl, bl, left.setup.target);
    const SmacForces fr = Eval(cr, br, right.setup.target);
    ASSERT_GT(fl.loaded_rays, 0);
    const double scale = std::hypot(fl.on_target.fx_N, fl.on_target.fy_N);
    const double tol = 1e-9 * scale;
    EXPECT_NEAR(fr.on_target.fx_N, fl.on_target.fx_N, tol) << depth_m;
    EXPECT_NEAR(fr.on_target.fy_N, -fl.on_target.fy_N, tol) << depth_m;
    EXPECT_NEAR(fr.on_target.mz_Nm, -fl.on_target.mz_Nm, tol) << depth_m;
    EXPECT_NEAR(fr.on_bullet.fx_N, fl.on_bullet.fx_N, tol) << depth_m;
    EXPECT_NEAR(fr.on_bullet.fy_N, -fl.on_bullet.fy_N, tol) << depth_m;
    EXPECT_NEAR(fr.on_bullet.mz_Nm, -fl.on_bullet.mz_Nm, tol) << depth_m;
    EXPECT_NEAR(fr.normal_N, fl.normal_N, tol) << depth_m;
  }
}

TEST(SmacCrush, WorkDoneOnTheCrushIsNeverNegative) {
  for (const char* sweep : {"target", "bullet"}) {
    Pose p = PoseOf({std::string("smac.interface_rays=\"") + sweep + "\""});
    SmacContact contact(p.scenario, p.setup.geometry);
    // In to 3 cm, back to 0.5 cm, in to 4.5 cm, out: 1 mm steps, committed at each.
    std::vector<double> path;
    for (double d = 0.0; d < 0.03; d += 0.001) path.push_back(d);
    for (double d = 0.03; d > 0.005; d -= 0.001) path.push_back(d);
    for (double d = 0.005; d < 0.045; d += 0.001) path.push_back(d);
    for (double d = 0.045; d > -0.01; d -= 0.001) path.push_back(d);
    double work_J = 0.0, min_work_J = 0.0;
    PlanarBodyState prev = Pushed(p, path.front());
    double fx_prev = 0.0, fy_prev = 0.0;
    for (double d : path) {
      const PlanarBodyState b = Pushed(p, d);
      const SmacForces f = Eval(contact, b, p.setup.target);
      // The target sits at the origin heading along x: its frame is the inertial one.
      work_J += 0.5 * (f.on_target.fx_N + fx_prev) * (b.x_m - prev.x_m) +
                0.5 * (f.on_target.fy_N + fy_prev) * (b.y_m - prev.y_m);
      min_work_J = std::min(min_work_J, work_J);
      contact.Commit(b, p.setup.target);
      prev = b;
      fx_prev = f.on_target.fx_N;
      fy_prev = f.on_target.fy_N;
    }
    // Tolerance: the trapezoid rule's error on the 1 mm steps of a kinked law.
    EXPECT_GE(min_work_J, -1e-6) << sweep;
    EXPECT_GT(work_J, 1.0) << sweep;  // energy is left in the permanent crush
    EXPECT_GT(contact.MaxTargetCrush_m(), 0.0) << sweep;
  }
}

}  // namespace
}  // namespace sideswipe::analytic
