// The vehicle-vehicle contact callback: see contact_callback.h for the model.
#include "scenes/contact_callback.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.h"

namespace sideswipe::scenes {
namespace {

/// A manifold normal this far from the struck side's normal (cosine) belongs to another face:
/// the corner has passed the end of the side [-].
constexpr double kSideNormalCosine = 0.9;
/// A manifold point on the bullet farther than this from its striking corner's vertical edge is
/// not the corner (box-box clipping of coplanar faces can report such points) [m].
constexpr double kCornerEdgeTolerance_m = 0.01;
/// A manifold point this far from the striking corner and this deep is a second contact [m]: the
/// first contact's own points (the corner, and where the striking end's face leaves the struck
/// side, a few overlaps from the corner) lie well within 0.3 m; 1 mm as the planar models.
constexpr double kSecondContactDistance_m = 0.3;
constexpr double kSecondContactDepth_m = 1e-3;

}  // namespace

VehicleContact::VehicleContact(PhysicsWorld& world, SceneVehicle& bullet, SceneVehicle& target,
                               const analytic::ContactPairGeometry& geometry,
                               const core::ContactParams& params, const StickSettings& stick,
                               const core::EffectsParams& effects)
    : world_(world),
      bullet_(bullet),
      target_(target),
      geometry_(geometry),
      law_(analytic::ContactLaw::Of(params.law, effects)),
      friction_(params.mu_slide),
      stick_(stick) {
  world.dispatcher().SetNoResponsePair(&bullet.body(), &target.body());
  world.AddPreTickHook([this](double dt) { PreTick(dt); });
  min_position_m_ = max_position_m_ = reading_.position_m = 0.0;
}

void VehicleContact::Open(double t, const std::string& reason) {
  if (mode_ != Mode::kOpen && mode_ != Mode::kEnded) {
    separated_ = true;
    separation_t_s_ = t;
    separation_reason_ = reason;
  }
  CloseEpisode(t);
}

void VehicleContact::NoteTouchAwayFromCorner(double t, double from_corner_m) {
  // A second contact this callback has no law for (the world lets the pair pass through each
  // other, physics_world.h). Once the corner has let go, the run ends there (scene3d_model.cpp);
  // while it is held, the touch is listed as an episode not applied (a failed check) and the run
  // goes on.
  const bool released = has_touched_ && (mode_ == Mode::kOpen || mode_ == Mode::kEnded);
  if ((released && second_contact_) || (!released && unapplied_touch_)) return;
  std::ostringstream what;
  what << "second contact at t = " << t << " s, " << from_corner_m
       << " m from the striking corner (not modelled by the 3-D scene"
       << (released ? ")" : "; the bodies pass through each other there)");
  if (released) second_contact_ = what.str();
  unapplied_touch_ = true;
  core::ContactEpisode& ep = episodes_.emplace_back();
  ep.start_s = ep.end_s = t;
  ep.corner = "a point " + std::to_string(from_corner_m) + " m from the striking corner";
  ep.side = "the other car";
  ep.applied = false;
  AddEvent(t, what.str());
}

void VehicleContact::OpenEpisode(double t, double closing_speed_mps, double position_m) {
  first_open_ = episodes_.size();
  core::ContactEpisode& ep = episodes_.emplace_back();
  ep.start_s = ep.end_s = t;
  ep.corner = std::string("bullet ") + (geometry_.corner_y_m > 0.0 ? "right " : "left ") +
              (geometry_.corner_x_m > 0.0 ? "front" : "rear");
  ep.side = std::string("target ") + (geometry_.sigma > 0.0 ? "left" : "right");
  ep.closing_speed_mps = closing_speed_mps;
  episode_min_m_ = episode_max_m_ = position_m;
  episode_open_ = true;
}

void VehicleContact::CloseEpisode(double t) {
  if (!episode_open_) return;
  core::ContactEpisode& ep = episodes_[first_open_];
  ep.end_s = t;
  ep.ended = true;
  ep.damage_length_m = episode_max_m_ - episode_min_m_;
  episode_open_ = false;
}

void VehicleContact::PreTick(double dt) {
  const double t = world_.time_s();
  force_on_target_N_.setValue(0.0, 0.0, 0.0);
  reading_.state = core::ContactState::kOpen;
  reading_.points = 0;
  reading_.overlap_m = reading_.overlap_rate_mps = 0.0;
  reading_.normal_force_N = reading_.tangent_force_N = reading_.slip_mps = 0.0;
  if (mode_ == Mode::kEnded) return;

  // The manifold at the current poses (the world's own collision pass comes after this callback
  // and skips this pair, physics_world.h), without points cached from earlier steps: a cached
  // point keeps the target's material point of its time, which lags behind a sliding corner.
  btRigidBody& tb = target_.body();
  btRigidBody& bb = bullet_.body();
  btDispatcher& dispatcher = *world_.world().getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    if ((manifold->getBody0() == &tb && manifold->getBody1() == &bb) ||
        (manifold->getBody0() == &bb && manifold->getBody1() == &tb)) {
      manifold->clearManifold();
    }
  }
  world_.dispatcher().ProcessPair(world_.world());
  btVector3 p_sum(0, 0, 0), c_sum(0, 0, 0), n_sum(0, 0, 0);
  double depth_sum = 0.0;
  int count = 0;
  const btTransform& bullet_tf = bb.getCenterOfMassTransform();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool target_is_a = manifold->getBody0() == &tb && manifold->getBody1() == &bb;
    const bool target_is_b = manifold->getBody0() == &bb && manifold->getBody1() == &tb;
    if (!target_is_a && !target_is_b) continue;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& pt = manifold->getContactPoint(i);
      if (!(pt.getDistance() < 0.0)) continue;
      const btVector3& c_point = target_is_b ? pt.m_positionWorldOnA : pt.m_positionWorldOnB;
      const btVector3 c_local = bullet_tf.invXform(c_point);
      const double from_corner_m =
          std::hypot(c_local.x() - geometry_.corner_x_m, c_local.z() - geometry_.corner_y_m);
      if (from_corner_m > kSecondContactDistance_m && -pt.getDistance() > kSecondContactDepth_m) {
        NoteTouchAwayFromCorner(t, from_corner_m);
      }
      if (from_corner_m > kCornerEdgeTolerance_m) continue;
      p_sum += target_is_b ? pt.m_positionWorldOnB : pt.m_positionWorldOnA;
      c_sum += c_point;
      n_sum += target_is_b ? -pt.m_normalWorldOnB : pt.m_normalWorldOnB;
      depth_sum += -pt.getDistance();
      ++count;
    }
  }

  const btTransform& target_tf = tb.getCenterOfMassTransform();
  if (count == 0) {
    if (mode_ != Mode::kOpen) {
      Open(t, "overlap closed");
      AddEvent(t, "vehicles separate");
      mode_ = Mode::kOpen;
    }
    return;
  }
  const btVector3 p_world = p_sum / count;
  const btVector3 c_world = c_sum / count;
  const btVector3 n_in = n_sum.normalized();
  const double overlap_m = depth_sum / count;
  const btVector3 p_target = target_tf.invXform(p_world);
  const btVector3 side_normal = target_tf.getBasis() * btVector3(0.0, 0.0, geometry_.sigma);
  reading_.points = count;
  reading_.position_m = p_target.x();
  reading_.height_m = p_world.y();
  reading_.height_on_target_m = p_target.y();
  if (p_target.x() > geometry_.side_front_x_m || p_target.x() < geometry_.side_rear_x_m ||
      n_in.dot(side_normal) < kSideNormalCosine) {
    if (mode_ != Mode::kOpen || !separated_) {
      separated_ = true;
      separation_t_s_ = t;
      separation_reason_ = "corner passed the end of the side";
    }
    mode_ = Mode::kEnded;
    ended_ = true;
    CloseEpisode(t);
    AddEvent(t, "corner passes the end of the target's side");
    return;
  }

  // Relative velocity of the bullet's corner over the target's material point at P.
  const btVector3 rc_b = c_world - bb.getCenterOfMassPosition();
  const btVector3 rp_t = p_world - tb.getCenterOfMassPosition();
  const btVector3 rel = bb.getVelocityInLocalPoint(rc_b) - tb.getVelocityInLocalPoint(rp_t);
  btVector3 tangent = target_tf.getBasis().getColumn(0);
  tangent = (tangent - n_in * tangent.dot(n_in)).normalized();
  const double slip_mps = rel.dot(tangent);
  const double overlap_rate_mps = rel.dot(n_in);
  const double raw_normal_N = law_.Force_N(overlap_m, overlap_rate_mps);
  law_.Commit(overlap_m);
  reading_.overlap_m = overlap_m;
  reading_.overlap_rate_mps = overlap_rate_mps;
  reading_.slip_mps = slip_mps;
  if (!(raw_normal_N > 0.0)) {
    if (mode_ != Mode::kOpen) {
      Open(t, "overlap closed");
      AddEvent(t, "vehicles separate");
      mode_ = Mode::kOpen;
    }
    return;
  }
  const double normal_N = raw_normal_N;

  if (mode_ == Mode::kOpen) {
    mode_ = slip_mps >= 0.0 ? Mode::kSlidePositive : Mode::kSlideNegative;
    if (has_touched_) AddEvent(t, "contact closes again");
    OpenEpisode(t, rel.length(), p_target.x());
    if (!has_touched_) min_position_m_ = max_position_m_ = p_target.x();
    has_touched_ = true;
    separated_ = false;
  }

  double tangent_N = 0.0;
  if (mode_ == Mode::kSlidePositive || mode_ == Mode::kSlideNegative) {
    const int direction = mode_ == Mode::kSlidePositive ? 1 : -1;
    if (slip_mps * direction <= 0.0) {
      // Sliding stopped inside the last step: anchor the tangential spring here.
      mode_ = Mode::kStuck;
      spring_elongation_m_ = 0.0;
      const double m_eff_kg = 1.0 / (bb.computeImpulseDenominator(c_world, tangent) +
                                     tb.computeImpulseDenominator(p_world, tangent));
      const double omega = 2.0 * std::numbers::pi * stick_.frequency_hz;
      stick_k_N_per_m_ = m_eff_kg * omega * omega;
      stick_c_N_s_per_m_ = 2.0 * stick_.damping_ratio * omega * m_eff_kg;
      AddEvent(t, "contact sticks");
      if (!reached_common_velocity_) {
        reached_common_velocity_ = true;
        const double before = previous_slip_mps_ * direction, after = slip_mps * direction;
        const double fraction = before > 0.0 ? before / (before - after) : 1.0;
        common_velocity_t_s_ = t - dt + dt * std::clamp(fraction, 0.0, 1.0);
      }
    } else {
      tangent_N = friction_.SlidingForce_N(normal_N, direction);
    }
  }
  if (mode_ == Mode::kStuck) {
    spring_elongation_m_ += slip_mps * dt;
    const double required_N =
        stick_k_N_per_m_ * spring_elongation_m_ + stick_c_N_s_per_m_ * slip_mps;
    if (friction_.StickMargin_N(normal_N, required_N) < 0.0) {
      const int direction = analytic::StickSlipFriction::ReleaseDirection(required_N);
      mode_ = direction > 0 ? Mode::kSlidePositive : Mode::kSlideNegative;
      tangent_N = friction_.SlidingForce_N(normal_N, direction);
      AddEvent(t, "contact releases into sliding");
    } else {
      tangent_N = required_N;
    }
  }
  previous_slip_mps_ = slip_mps;

  // Force on the target at P; its negative on the bullet at the corner C.
  force_on_target_N_ = n_in * normal_N + tangent * tangent_N;
  tb.applyForce(force_on_target_N_, rp_t);
  bb.applyForce(-force_on_target_N_, rc_b);
  // The energy budget and the episode's impulse (the force is held over the step; horizontal
  // world axes x and z).
  work_J_ += force_on_target_N_.dot(rel) * dt;
  core::ContactEpisode& ep = episodes_[first_open_];
  ep.impulse_Ns[0] += force_on_target_N_.x() * dt;
  ep.impulse_Ns[1] += force_on_target_N_.z() * dt;
  ep.end_s = t + dt;
  episode_min_m_ = std::min(episode_min_m_, p_target.x());
  episode_max_m_ = std::max(episode_max_m_, p_target.x());
  ep.damage_length_m = episode_max_m_ - episode_min_m_;

  reading_.state =
      mode_ == Mode::kStuck ? core::ContactState::kStuck : core::ContactState::kSliding;
  reading_.normal_force_N = normal_N;
  reading_.tangent_force_N = tangent_N;
  min_position_m_ = std::min(min_position_m_, p_target.x());
  max_position_m_ = std::max(max_position_m_, p_target.x());
  peak_normal_N_ = std::max(peak_normal_N_, normal_N);
  peak_overlap_m_ = std::max(peak_overlap_m_, overlap_m);
}

}  // namespace sideswipe::scenes
