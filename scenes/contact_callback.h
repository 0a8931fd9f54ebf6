// The contact between the two vehicles of the 3-D scene (docs/model.md "Contact between the
// vehicles"), computed by a pre-tick callback from the manifold Bullet's narrowphase builds
// between the two chassis boxes (its rigid response is off, physics_world.h):
// - The manifold is brought to the current poses first: its cached points are dropped and the
//   narrowphase runs once more at the start of the step (otherwise it would describe the previous
//   step, and a cached point keeps the target's material point of its time).
// - Its points (at most 4: the corner's vertical edge clipped to the struck side; points elsewhere
//   on the bullet, which box-box clipping of coplanar faces can produce, are dropped) are reduced
//   to one overlap d (mean penetration depth along the side's normal), one point P on the target
//   (mean of the points on the target's side, the corner's projection on it) and the corner point
//   C on the bullet. One force law evaluation on d: the stiffness does not change with the point
//   count.
// - Normal force F_n = max(law(d, dd/dt), 0) from analytic/contact_law.h, the planar model's law
//   with the scene's contact-law effects (damping, progressive stiffness, hysteresis), along the
//   side's inward normal; the law's hysteresis memory (deepest overlap) is committed once per step,
//   after the force, and it unloads along its line whenever d is below that memory; tangential
//   force along the side from analytic/stick_slip_friction.h: sliding F_t = mu_slide F_n against
//   the relative motion of C over the target's material point at P; stick regularised: when sliding
//   stops (the relative tangential velocity v_t changes sign) a tangential spring-damper F_t = k_t
//   z + c_t v_t is anchored there (z: relative displacement since), k_t = m_eff (2 pi f_s)^2 and
//   c_t = 2 zeta_s (2 pi f_s) m_eff with m_eff the pair's effective tangential mass at the contact;
//   when |F_t| would exceed mu_slide F_n the contact slides again in the direction of that force.
// - The force on the target acts at P, its negative on the bullet at C (linear momentum is
//   conserved by the contact; the couple F_t*d is the geometry's, as in the planar model).
// - The contact opens when F_n reaches zero and ends for good when P leaves the struck side
//   (the corner passed its front or rear end) or the manifold turns to another face.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analytic/contact_geometry.h"
#include "analytic/contact_law.h"
#include "analytic/stick_slip_friction.h"
#include "core/scenario.h"
#include "core/trajectory.h"
#include "scenes/physics_world.h"
#include "scenes/vehicle_body.h"

namespace sideswipe::scenes {

/// Settings of the regularised stick.
struct StickSettings {
  double frequency_hz = 40.0;  ///< Natural frequency of the tangential spring on m_eff [Hz].
  double damping_ratio = 1.0;  ///< Its damping ratio [-].
};

/// The contact at the start of the latest step, in the target frame where the rig has one.
struct ContactReading {
  core::ContactState state = core::ContactState::kOpen;
  int points = 0;                   ///< Manifold points used.
  double overlap_m = 0.0;           ///< d [m].
  double overlap_rate_mps = 0.0;    ///< dd/dt [m/s].
  double normal_force_N = 0.0;      ///< On the target along the side's inward normal [N].
  double tangent_force_N = 0.0;     ///< On the target along its side, + forward [N].
  double position_m = 0.0;          ///< Target-frame x of P, s(t) [m].
  double height_m = 0.0;            ///< Height of P above the ground [m].
  double height_on_target_m = 0.0;  ///< Height of P in the target's body frame, above its CG [m].
  double slip_mps = 0.0;            ///< Relative tangential velocity v_t [m/s].
};

/// An event of the contact (stick, release, separation, end of side).
struct ContactEvent {
  double t_s = 0.0;
  std::string what;
};

class VehicleContact {
 public:
  /// Registers itself as a pre-tick hook of `world`; `geometry` names the struck side and its
  /// ends (analytic/impact_setup.h); `effects` adds its contact-law effects to the law of
  /// `params` (its other effects are not the contact's).
  VehicleContact(PhysicsWorld& world, SceneVehicle& bullet, SceneVehicle& target,
                 const analytic::ContactPairGeometry& geometry, const core::ContactParams& params,
                 const StickSettings& stick, const core::EffectsParams& effects = {});

  const ContactReading& reading() const { return reading_; }
  const std::vector<ContactEvent>& events() const { return events_; }
  /// True once the first slide-to-stick transition has happened.
  bool reached_common_velocity() const { return reached_common_velocity_; }
  /// Time of that transition, interpolated inside its step [s].
  double common_velocity_t_s() const { return common_velocity_t_s_; }
  /// True after the contact opened or ended (and has not closed again).
  bool separated() const { return separated_; }
  double separation_t_s() const { return separation_t_s_; }
  const std::string& separation_reason() const { return separation_reason_; }
  /// Contact passed the end of the side: it never closes again.
  bool ended() const { return ended_; }
  double min_position_m() const { return min_position_m_; }
  double max_position_m() const { return max_position_m_; }
  double peak_normal_force_N() const { return peak_normal_N_; }
  double peak_overlap_m() const { return peak_overlap_m_; }
  /// The contact law with its memory.
  const analytic::ContactLaw& law() const { return law_; }
  /// Work the bodies did on the contact so far (its force times the corner's velocity over the
  /// side's material point, each step) [J]: the energy budget's contact term.
  double work_J() const { return work_J_; }
  /// Every contact episode so far (docs/model.md "Contact episodes"); damage_length_m holds the
  /// sliding extent only (the recorder adds the patch width).
  const std::vector<core::ContactEpisode>& episodes() const { return episodes_; }
  /// Set when the bodies touched away from the striking corner (a second contact, which this
  /// callback has no law for): what and when; the run ends there.
  const std::optional<std::string>& second_contact() const { return second_contact_; }
  /// The last force applied to the target, world frame [N] (tests).
  const btVector3& last_force_on_target_N() const { return force_on_target_N_; }

 private:
  enum class Mode { kOpen, kSlidePositive, kSlideNegative, kStuck, kEnded };
  void PreTick(double dt);
  void Open(double t, const std::string& reason);
  void AddEvent(double t, std::string what) { events_.push_back({t, std::move(what)}); }
  void OpenEpisode(double t, double closing_speed_mps, double position_m);
  /// The bodies touch `from_corner_m` [m] away from the striking corner at t: a second contact.
  void NoteTouchAwayFromCorner(double t, double from_corner_m);
  void CloseEpisode(double t);

  PhysicsWorld& world_;
  SceneVehicle& bullet_;
  SceneVehicle& target_;
  analytic::ContactPairGeometry geometry_;
  analytic::ContactLaw law_;
  analytic::StickSlipFriction friction_;
  StickSettings stick_;
  Mode mode_ = Mode::kOpen;
  double spring_elongation_m_ = 0.0;  ///< z of the stuck contact [m].
  double stick_k_N_per_m_ = 0.0;
  double stick_c_N_s_per_m_ = 0.0;
  double previous_slip_mps_ = 0.0;
  bool has_touched_ = false;
  ContactReading reading_;
  std::vector<ContactEvent> events_;
  bool reached_common_velocity_ = false;
  double common_velocity_t_s_ = 0.0;
  bool separated_ = false;
  double separation_t_s_ = 0.0;
  std::string separation_reason_;
  bool ended_ = false;
  double min_position_m_ = 0.0, max_position_m_ = 0.0;
  double peak_normal_N_ = 0.0, peak_overlap_m_ = 0.0;
  btVector3 force_on_target_N_{0.0, 0.0, 0.0};
  double work_J_ = 0.0;
  std::vector<core::ContactEpisode> episodes_;
  double episode_min_m_ = 0.0, episode_max_m_ = 0.0;
  bool episode_open_ = false;
  std::optional<std::string> second_contact_;
  bool unapplied_touch_ = false;  ///< A touch away from the corner is listed already.
  std::size_t first_open_ = 0;    ///< The open first-pair episode in episodes_.
};

}  // namespace sideswipe::scenes
