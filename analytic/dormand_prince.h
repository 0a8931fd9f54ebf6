// Explicit Runge-Kutta 5(4) pair of Dormand and Prince (J. Comp. Appl. Math. 6, 1980) with the
// fourth-order continuous extension of Hairer, Norsett and Wanner (Solving ODEs I, sec. II.6,
// code DOPRI5). One step: seven stages, the last reused as the first of the next (FSAL); the
// dense output lets events be located inside a step without re-integrating.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace sideswipe::analytic {

template <int N>
class DormandPrince {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  /// One attempted step and its continuous extension.
  struct Step {
    double t0_s = 0.0;
    double h_s = 0.0;
    Vector y0, y1;            ///< State at t0 and t0 + h.
    Vector f1;                ///< Derivative at t0 + h (FSAL).
    Vector c2, c3, c4, c5;    ///< Dense-output coefficients.
    double error_norm = 0.0;  ///< Scaled RMS local error; <= 1 is acceptable.
  };

  /// Attempts a step of `h_s` from (t0_s, y0) with derivative f0 = f(t0, y0). `f(t, y)` returns
  /// dy/dt. The error norm counts the first `norm_size` components (the rest must be constant).
  template <class F>
  static void Attempt(F& f, double t0_s, const Vector& y0, const Vector& f0, double h_s,
                      double rel_tol, double abs_tol, Step& out, int norm_size = N) {
    constexpr double a21 = 1.0 / 5.0;
    constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                     a54 = -212.0 / 729.0;
    constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                     a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
    constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                     b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
    constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                     e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    const double h = h_s;
    const Vector& k1 = f0;
    const Vector k2 = f(t0_s + 0.2 * h, y0 + h * a21 * k1);
    const Vector k3 = f(t0_s + 0.3 * h, y0 + h * (a31 * k1 + a32 * k2));
    const Vector k4 = f(t0_s + 0.8 * h, y0 + h * (a41 * k1 + a42 * k2 + a43 * k3));
    const Vector k5 = f(t0_s + 8.0 / 9.0 * h, y0 + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const Vector k6 = f(t0_s + h, y0 + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    out.y1 = y0 + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    out.f1 = f(t0_s + h, out.y1);
    const Vector& k7 = out.f1;
    const Vector err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    double sum = 0.0;
    for (int i = 0; i < norm_size; ++i) {
      const double scale = abs_tol + rel_tol * std::max(std::abs(y0[i]), std::abs(out.y1[i]));
      const double ratio = err[i] / scale;
      sum += ratio * ratio;
    }
    out.error_norm = std::sqrt(sum / norm_size);
    out.t0_s = t0_s;
    out.h_s = h;
    out.y0 = y0;
    out.c2 = out.y1 - y0;
    out.c3 = h * k1 - out.c2;
    out.c4 = out.c2 - h * k7 - out.c3;
    out.c5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
  }

  /// State at `t_s` inside the step (fourth-order interpolant).
  static Vector Dense(const Step& s, double t_s) {
    const double th = (t_s - s.t0_s) / s.h_s;
    const double th1 = 1.0 - th;
    return s.y0 + th * (s.c2 + th1 * (s.c3 + th * (s.c4 + th1 * s.c5)));
  }

  /// State and its time derivative at `t_s` inside the step, from the interpolant (the derivative
  /// is third order and equals f at both ends of the step).
  static void DenseWithDerivative(const Step& s, double t_s, Vector& y, Vector& dydt) {
    const double th = (t_s - s.t0_s) / s.h_s;
    const double th1 = 1.0 - th;
    const double inv_h = 1.0 / s.h_s;
    for (int i = 0; i < N; ++i) {
      const double inner = s.c4[i] + th1 * s.c5[i];
      const double q = s.c3[i] + th * inner;
      const double p = s.c2[i] + th1 * q;
      const double dp = -q + th1 * (s.c4[i] + (th1 - th) * s.c5[i]);
      y[i] = s.y0[i] + th * p;
      dydt[i] = (p + th * dp) * inv_h;
    }
  }

  /// Next step size from the error norm of an attempt (order 5 controller, safety 0.9).
  static double NextStep(double h_s, double error_norm) {
    const double factor =
        error_norm == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(error_norm, -0.2), 0.2, 5.0);
    return h_s * factor;
  }
};

}  // namespace sideswipe::analytic
