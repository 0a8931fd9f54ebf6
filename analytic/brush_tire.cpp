// The brush tire: see brush_tire.h.
#include "analytic/brush_tire.h"

#include <algorithm>
#include <cmath>

namespace sideswipe::analytic {
namespace {

/// Smallest sliding deflection the saturation rate divides by [m]: a tire with no grip left (a
/// lateral limit of zero) still gets a finite rate.
constexpr double kMinSlidingDeflection_m = 1e-4;

}  // namespace

double FialaForce_N(double s, double c, double l) {
  if (!(l > 0.0) || !(c > 0.0)) return 0.0;
  const double a = std::abs(s);
  if (a >= 3.0 * l / c) return std::copysign(l, s);
  return c * s - c * c * a * s / (3.0 * l) + c * c * c * s * s * s / (27.0 * l * l);
}

double BrushEnergy_J(const BrushAxle& axle, double y_m, double limit_N) {
  const double c = axle.cornering_N_per_rad, l = limit_N, sigma = axle.relaxation_m;
  if (!(l > 0.0) || !(c > 0.0)) return 0.0;
  const double a = std::abs(y_m) / sigma, sliding = 3.0 * l / c;
  if (a >= sliding) return sigma * (2.25 * l * l / c + l * (a - sliding));
  return sigma * (0.5 * c * a * a - c * c * a * a * a / (9.0 * l) +
                  c * c * c * a * a * a * a / (108.0 * l * l));
}

BrushResult EvaluateBrush(const BrushAxle& axle, double y_m, double u_w_mps, double v_w_mps,
                          double limit_N) {
  const double sigma = axle.relaxation_m, c = axle.cornering_N_per_rad;
  const double l = std::max(limit_N, 0.0);
  // As the friction circle's lateral share L falls (hard braking), so does the sliding
  // deflection; its floor keeps the collapse of the tread's deflection a fast transient rather
  // than an infinitely stiff one.
  const double sliding_m = std::max({c > 0.0 ? 3.0 * l * sigma / c : 0.0,
                                     axle.min_sliding_deflection_m, kMinSlidingDeflection_m});
  const double q = y_m / sliding_m;
  const double lambda_per_s = std::abs(u_w_mps) / sigma + std::abs(v_w_mps) * q * q / sliding_m;
  BrushResult out;
  out.deflection_rate_mps = v_w_mps - lambda_per_s * y_m;
  const double brush_N = FialaForce_N(y_m / sigma, c, l);
  const double fade = std::max(0.0, 1.0 - std::abs(u_w_mps) / axle.fade_speed_mps);
  const double room_N = std::max(l - std::abs(brush_N), 0.0);
  const double damp_N = std::clamp(axle.damping_N_s_per_m * fade * v_w_mps, -room_N, room_N);
  out.force_N = -(brush_N + damp_N);
  return out;
}

}  // namespace sideswipe::analytic
