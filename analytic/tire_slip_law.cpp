// A tire lateral law in place of the grip constraint: see tire_slip_law.h.
#include "analytic/tire_slip_law.h"

#include <algorithm>
#include <cmath>

#include "analytic/generic_force_terms.h"

namespace sideswipe::analytic {

TireLaw TireLaw::Of(const core::VehicleParams& vehicle, double mu_tire,
                    std::vector<core::GenericTerm> terms) {
  TireLaw law;
  law.terms = std::move(terms);
  const AxleModel loads = AxleModel::FromVehicle(vehicle, 1.0);  // limits at mu 1: the loads
  law.a_m = loads.a_m;
  law.b_m = loads.b_m;
  law.front_load_N = loads.front_limit_N;
  law.rear_load_N = loads.rear_limit_N;
  law.mu = mu_tire;
  return law;
}

TermInputs TireLaw::AxleInputs(int axle, const PlanarBodyState& body) const {
  TermInputs in;
  in.axle_vy_mps = axle == 0 ? body.v_mps + body.r_radps * a_m : body.v_mps - body.r_radps * b_m;
  in.axle_speed_mps = std::max(std::abs(body.u_mps), kCorneringMinSpeed_mps);
  in.axle_load_N = axle == 0 ? front_load_N : rear_load_N;
  return in;
}

double TireLaw::AxleForce_N(int axle, const PlanarBodyState& body) const {
  const TermInputs in = AxleInputs(axle, body);
  double f = 0.0;
  for (const core::GenericTerm& t : terms) f += t.coefficient * FeatureValue(t.feature, in, 0);
  const double cap = mu * in.axle_load_N;
  return std::clamp(f, -cap, cap);
}

void TireLaw::AddTo(const PlanarBodyState& body, BodyWrench& wrench) const {
  if (terms.empty()) return;
  const double front = AxleForce_N(0, body), rear = AxleForce_N(1, body);
  wrench.fy_N += front + rear;
  wrench.mz_Nm += a_m * front - b_m * rear;
}

}  // namespace sideswipe::analytic
