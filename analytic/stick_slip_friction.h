// Coulomb friction between the sliding surfaces of the two vehicles (paper eq. 2 and Methods step
// 3; docs/model.md "Contact between the vehicles"). Sliding: F_t = mu_slide*F_n along the corner's
// sliding direction relative to the target's material point. Stuck: F_t is whatever keeps the
// relative tangential velocity at zero, as long as |F_t| <= mu_slide*F_n; beyond that sliding
// resumes in the direction of the required force. The planar model and the Bullet callback both use
// this.
#pragma once

#include <cmath>

namespace sideswipe::analytic {

class StickSlipFriction {
 public:
  explicit StickSlipFriction(double mu_slide) : mu_(mu_slide) {}

  /// Coefficient of sliding friction [-].
  double mu() const { return mu_; }
  /// Largest tangential force the contact can carry at normal force `normal_N` [N].
  double Limit_N(double normal_N) const { return mu_ * std::max(normal_N, 0.0); }
  /// Sliding force on the target [N] for sliding direction `direction` (+1: the corner slides
  /// toward the target's +x relative to it, -1: toward -x).
  double SlidingForce_N(double normal_N, int direction) const {
    return direction * Limit_N(normal_N);
  }
  /// Margin of a stuck contact [N]: positive while the required force is within the limit.
  double StickMargin_N(double normal_N, double required_N) const {
    return Limit_N(normal_N) - std::abs(required_N);
  }
  /// Direction sliding takes when a stuck contact releases under `required_N`.
  static int ReleaseDirection(double required_N) { return required_N >= 0.0 ? 1 : -1; }

 private:
  double mu_;  ///< [-]
};

}  // namespace sideswipe::analytic
