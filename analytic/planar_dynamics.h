// Right-hand side of the planar model for one discrete mode (axle states and contact state): the
// contact force from the force law and stick-slip friction, each vehicle's Table 1 solve, the
// stick force that holds the relative tangential velocity at zero, and the event functions whose
// sign change ends the mode. Newton's third law couples the vehicles (model.md, eq. 3):
//   on the target (target frame, at P):   F_t = (F_tan, sigma*F_n)
//   on the bullet (bullet frame, at C):   F_b = -R(theta)^T F_t
// Second contact model (ContactModel::kSmac): the EDSMAC-style crush contact of smac_contact.h
// replaces the spring and the stick-slip friction; tires, axle modes and their events are shared.
// It has no stick: its friction ramps in below ZETAV, and the contact mode only labels whether the
// mean sliding speed is above ZETAV (kSlide*) or below (kStuck, "common velocity" within ZETAV).
// Its crush memory changes only through CommitStep, after each accepted step.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>

#include "analytic/contact_geometry.h"
#include "analytic/force_law.h"
#include "analytic/smac_contact.h"
#include "analytic/stick_slip_friction.h"
#include "analytic/tire_axle.h"
#include "core/scenario.h"

namespace sideswipe::analytic {

inline constexpr int kStateSize = 12;  ///< bullet (x, y, psi, u, v, r), then target.
using PlanarState = Eigen::Matrix<double, kStateSize, 1>;

/// Which contact model couples the vehicles.
enum class ContactModel {
  kSpring,  ///< The paper's force law with stick-slip friction (model.md).
  kSmac,    ///< The EDSMAC-style crush contact (smac_contact.h).
};

enum class ContactMode { kOpen, kSlidePositive, kSlideNegative, kStuck, kEnded };

inline bool IsActive(ContactMode m) {
  return m == ContactMode::kSlidePositive || m == ContactMode::kSlideNegative ||
         m == ContactMode::kStuck;
}

/// Discrete state of the run: [vehicle 0 bullet, 1 target][axle 0 front, 1 rear], and the contact.
struct PlanarMode {
  std::array<std::array<AxleMode, 2>, 2> axle{};
  ContactMode contact = ContactMode::kOpen;
  bool operator==(const PlanarMode&) const = default;
};

/// Indices of the event functions. Each is positive while its part of the mode stays valid.
enum EventIndex : int {
  kBulletFront = 0,
  kBulletRear,
  kTargetFront,
  kTargetRear,
  kFriction,    ///< sliding: slip velocity along the slide; stuck: stick margin
  kActivation,  ///< active: unclamped normal force; open: minus the re-contact measure
  kSideEnds,    ///< distance of the corner from the nearer end of the side
  kEventCount
};

/// Everything known at one (state, mode).
struct PlanarEvaluation {
  PlanarState derivative;
  std::array<AxleResponse, 2> vehicle;  ///< bullet, target
  ContactKinematics kin;
  double normal_N = 0.0;            ///< Normal force on the target, >= 0 [N].
  double raw_normal_N = 0.0;        ///< Force law's value before clamping [N].
  double tangent_N = 0.0;           ///< Tangential force on the target, target x [N].
  double contact_position_m = 0.0;  ///< Contact position along the side, target x [m].
  double contact_overlap_m = 0.0;   ///< Overlap (spring: d_lat; crush: largest ray overlap) [m].
  std::array<double, kEventCount> event{};
};

/// The fixed parts of a run: vehicles, contact pair, laws.
class PlanarDynamics {
 public:
  PlanarDynamics(const core::Scenario& scenario, const ContactPairGeometry& geometry,
                 ContactModel model = ContactModel::kSpring);

  /// Evaluates the model at `state` in `mode`.
  PlanarEvaluation Evaluate(const PlanarState& state, const PlanarMode& mode) const;

  const AxleModel& axle_model(int vehicle) const { return axle_model_[vehicle]; }
  const ContactPairGeometry& geometry() const { return geometry_; }
  const StickSlipFriction& friction() const { return friction_; }
  const ForceLaw& force_law() const { return *force_law_; }
  ContactModel contact_model() const { return smac_ ? ContactModel::kSmac : ContactModel::kSpring; }
  /// The crush contact (nullptr for the spring model).
  const SmacContact* smac() const { return smac_.get(); }
  /// Crush model: updates the crush memory to `state` (after an accepted step); no-op otherwise.
  void CommitStep(const PlanarState& state);

  static PlanarBodyState Body(const PlanarState& s, int vehicle) {
    const int o = 6 * vehicle;
    return {s[o], s[o + 1], s[o + 2], s[o + 3], s[o + 4], s[o + 5]};
  }

 private:
  /// Both vehicles' responses to a tangential force `tangent_N` on the target.
  void Respond(const PlanarState& state, const PlanarMode& mode, const ContactKinematics& kin,
               double normal_N, double tangent_N, std::array<AxleResponse, 2>& out) const;
  /// Both vehicles' responses to the given contact wrenches (each in its own body frame).
  void RespondToWrenches(const PlanarState& state, const PlanarMode& mode,
                         const BodyWrench& on_bullet, const BodyWrench& on_target,
                         std::array<AxleResponse, 2>& out) const;
  /// State derivative and the tire events of `e.vehicle`.
  void FinishVehicles(const PlanarState& state, const PlanarMode& mode, const HeadingTrig& trig,
                      PlanarEvaluation& e) const;
  PlanarEvaluation EvaluateSmac(const PlanarState& state, const PlanarMode& mode) const;

  std::array<AxleModel, 2> axle_model_;
  ContactPairGeometry geometry_;
  StickSlipFriction friction_;
  std::unique_ptr<ForceLaw> force_law_;
  std::unique_ptr<SmacContact> smac_;
};

}  // namespace sideswipe::analytic
