// Generic force terms in the scene format: see generic_terms.h.
#include "core/generic_terms.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"

namespace sideswipe::core {

namespace {
/// Names of the features only synth's truths use.
constexpr std::string_view kTruthFeaturePrefix = "truth_";
}  // namespace

std::string_view PlaceBody(TermPlace place) {
  const int p = static_cast<int>(place);
  if (place == TermPlace::kBulletTires) return "bullet";
  if (place == TermPlace::kTargetTires) return "target";
  if (place == TermPlace::kBulletRoll) return "bullet";
  if (place == TermPlace::kTargetRoll) return "target";
  return p < 3 ? "bullet" : p < 6 ? "target" : "contact";
}

std::string_view PlaceDirection(TermPlace place) {
  static constexpr std::array<std::string_view, kTermPlaceCount> kNames{
      "x",          "y",        "yaw",   "x",     "y",    "yaw", "normal",
      "tangential", "friction", "tires", "tires", "roll", "roll"};
  return kNames[static_cast<int>(place)];
}

bool IsLawPlace(TermPlace place) {
  return place == TermPlace::kContactFriction || place == TermPlace::kBulletTires ||
         place == TermPlace::kTargetTires;
}

bool IsRollPlace(TermPlace place) {
  return place == TermPlace::kBulletRoll || place == TermPlace::kTargetRoll;
}

TermPlace TirePlace(int vehicle) {
  return vehicle == 0 ? TermPlace::kBulletTires : TermPlace::kTargetTires;
}

std::string PlaceKey(TermPlace place) {
  return "term_" + std::string(PlaceBody(place)) + "_" + std::string(PlaceDirection(place));
}

std::string_view PlaceUnit(TermPlace place) {
  if (place == TermPlace::kContactFriction) return "-";
  return PlaceDirection(place) == "yaw" || IsRollPlace(place) ? "N m" : "N";
}

const std::vector<TermFeature>& TermFeatures() {
  // Smoothed signs use tanh(x / x_ref) with x_ref 0.05 m/s or 0.05 rad/s (analytic/
  // generic_force_terms.h): friction-like terms that do not chatter. New features go at the end
  // (the index is the id).
  constexpr TermDomain kV = TermDomain::kVehicle, kC = TermDomain::kContact, kA = TermDomain::kAxle;
  static const std::vector<TermFeature> kFeatures = {
      {"du", "m/s", kV, "the vehicle's forward-speed change since first contact"},
      {"dv", "m/s", kV, "the vehicle's lateral-speed change since first contact"},
      {"r", "rad/s", kV, "the vehicle's yaw rate"},
      {"u", "m/s", kV, "the vehicle's forward speed"},
      {"v", "m/s", kV, "the vehicle's lateral speed"},
      {"sgn_u", "-", kV, "the sign of the vehicle's forward speed (friction-like)"},
      {"sgn_v", "-", kV, "the sign of the vehicle's lateral speed (friction-like)"},
      {"sgn_r", "-", kV, "the sign of the vehicle's yaw rate (friction-like)"},
      {"contact", "-", kC, "1 while the vehicles are in contact"},
      {"d", "m", kC, "the overlap"},
      {"dd", "m/s", kC, "the overlap rate"},
      {"fn", "N", kC, "the contact normal force"},
      {"ft", "N", kC, "the contact tangential force"},
      {"s", "m", kC, "the contact point's travel along the side since first contact"},
      {"vs", "m/s", kC, "the sliding speed along the side"},
      {"sgn_vs", "-", kC, "the sign of the sliding speed (friction-like)"},
      {"fn*d", "N m", kC, "the normal force times the overlap"},
      {"fn*dd", "N m/s", kC, "the normal force times the overlap rate"},
      {"fn*s", "N m", kC, "the normal force times the contact point's travel"},
      {"fn*vs", "N m/s", kC, "the normal force times the sliding speed"},
      {"fn*sgn_vs", "N", kC, "the normal force times the sign of the sliding speed"},
      {"ft*s", "N m", kC, "the tangential force times the contact point's travel"},
      {"abs_vs", "m/s", kC, "the sliding speed's magnitude"},
      // The slip of one axle (tire laws): its lateral velocity v_axle, its slip angle
      // atan(v_axle / max(|u|, 1 m/s)) and its static load.
      {"alpha", "rad", kA, "the axle's slip angle"},
      {"alpha*load", "N rad", kA, "the axle's slip angle times its load"},
      {"vy", "m/s", kA, "the axle's lateral slip velocity"},
      {"vy*load", "N m/s", kA, "the axle's lateral slip velocity times its load"},
      // Truth features (the prefix kTruthFeaturePrefix): synth's truths made after the discovery
      // code, of kinds it holds no feature for (docs/diagnosis.md "Proof outside the library").
      // No place takes them (FeatureAllowed), so neither a scene nor the discovery can use them.
      {"truth_u_abs_u", "m2/s2", kV, "the vehicle's forward speed times its magnitude"},
      {"truth_sgn_dd", "-", kC, "the sign of the overlap rate (loading +, unloading -)"},
      {"truth_fn_unloading", "N", kC, "the normal force while the overlap shrinks"},
      // The roll of a body on its suspension and the contact height it moves (a model with body
      // roll, docs/body-roll.md; zero without it, so the screening skips them): what a physicist
      // tries next for a rolling body. fn*phi is the share of the normal force that a face tilted
      // by the roll turns out of the road plane (F_n sin(phi)).
      {"phi", "rad", kV, "the vehicle's roll angle (right side down positive)"},
      {"phi_rate", "rad/s", kV, "the vehicle's roll rate"},
      {"fn*phi", "N rad", kV, "the normal force times the vehicle's roll angle"},
      {"dh", "m", kC, "the contact height's change by the bodies' roll"},
      {"fn*dh", "N m", kC, "the normal force times the contact height's change"},
      {"ft*dh", "N m", kC, "the tangential force times the contact height's change"},
      {"fn*phi_t", "N rad", kC,
       "the normal force times the target's roll angle (the share a door tilted by the roll turns "
       "out of the road plane)"},
  };
  return kFeatures;
}

int FindTermFeature(std::string_view name) {
  const std::vector<TermFeature>& f = TermFeatures();
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

bool FeatureAllowed(TermPlace place, int feature) {
  if (feature < 0 || feature >= static_cast<int>(TermFeatures().size())) return false;
  if (TermFeatures()[static_cast<std::size_t>(feature)].name.rfind(kTruthFeaturePrefix, 0) == 0) {
    return false;
  }
  const TermDomain d = TermFeatures()[static_cast<std::size_t>(feature)].domain;
  if (place == TermPlace::kBulletTires || place == TermPlace::kTargetTires) {
    return d == TermDomain::kAxle;
  }
  if (d == TermDomain::kAxle) return false;
  return d == TermDomain::kContact || PlaceBody(place) != "contact";
}

std::string CoefficientUnit(TermPlace place, int feature) {
  const std::string place_unit(PlaceUnit(place));
  const std::string feature_unit(TermFeatures()[static_cast<std::size_t>(feature)].unit);
  if (place_unit == "-") return feature_unit == "-" ? "-" : "1/(" + feature_unit + ")";
  if (feature_unit == "-") return place_unit;
  if (feature_unit == place_unit) return "-";
  if (place_unit == "N" && feature_unit.rfind("N ", 0) == 0)
    return "1/(" + feature_unit.substr(2) + ")";
  if (place_unit == "N m" && feature_unit == "N") return "m";
  return place_unit + "/(" + feature_unit + ")";
}

namespace {

std::string FeatureNames(TermPlace place) {
  std::string names;
  for (std::size_t f = 0; f < TermFeatures().size(); ++f) {
    if (!FeatureAllowed(place, static_cast<int>(f))) continue;
    names += (names.empty() ? "" : ", ") + std::string(TermFeatures()[f].name);
  }
  return names;
}

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

}  // namespace

std::vector<GenericTerm> ParseTerms(TermPlace place, const std::string& text,
                                    const std::string& where) {
  std::vector<GenericTerm> out;
  const std::string expected =
      "a sum of coefficient*feature terms, e.g. \"-2800*sgn_u + "
      "0.05*ft\", with features from: " +
      FeatureNames(place);
  // Split at '+' and '-' that start a new term (not an exponent's sign, not a leading sign).
  std::vector<std::string> pieces;
  std::string current;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool sign = c == '+' || c == '-';
    const bool exponent =
        i > 0 && (text[i - 1] == 'e' || text[i - 1] == 'E') && i > 1 &&
        (std::isdigit(static_cast<unsigned char>(text[i - 2])) || text[i - 2] == '.');
    if (sign && !exponent && !Trim(current).empty()) {
      pieces.push_back(current);
      current.clear();
    }
    current += c;
  }
  if (!Trim(current).empty()) pieces.push_back(current);
  for (const std::string& raw : pieces) {
    std::string piece = Trim(raw);
    double sign = 1.0;
    if (!piece.empty() && (piece[0] == '+' || piece[0] == '-')) {
      sign = piece[0] == '-' ? -1.0 : 1.0;
      piece = Trim(piece.substr(1));
    }
    const std::size_t star = piece.find('*');
    if (star == std::string::npos) throw InputError(where, "\"" + text + "\"", expected);
    const std::string number = Trim(piece.substr(0, star));
    const std::string name = Trim(piece.substr(star + 1));
    char* end = nullptr;
    const double value = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(value)) {
      throw InputError(where, "\"" + text + "\"", expected);
    }
    const int feature = FindTermFeature(name);
    if (feature < 0) throw InputError(where, "feature \"" + name + "\"", expected);
    if (!FeatureAllowed(place, feature)) {
      throw InputError(where, "feature \"" + name + "\"",
                       "a feature this place takes (" + FeatureNames(place) + ")");
    }
    out.push_back({place, feature, sign * value});
  }
  return out;
}

std::string FormatTerms(const std::vector<GenericTerm>& terms, TermPlace place) {
  std::ostringstream out;
  out.precision(8);
  bool first = true;
  for (const GenericTerm& t : terms) {
    if (t.place != place) continue;
    if (!first) out << (t.coefficient < 0.0 ? " - " : " + ");
    out << (first ? t.coefficient : std::abs(t.coefficient)) << "*"
        << TermFeatures()[static_cast<std::size_t>(t.feature)].name;
    first = false;
  }
  return out.str();
}

}  // namespace sideswipe::core
