// Verifies the unit tables: exact conversion constants, conversion of each named unit to SI and
// back, and that an unknown unit is rejected with the list of the units that exist.
#include "core/units.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sideswipe::core::units {
namespace {

// Conversions are products of exact decimal constants: only rounding error remains.
constexpr double kRoundingTolerance = 1e-12;

TEST(UnitsTest, ExactConstants) {
  EXPECT_DOUBLE_EQ(kG_mps2, 9.80665);
  EXPECT_NEAR(kPoundForce_N, 4.4482216152605, kRoundingTolerance);
  EXPECT_NEAR(kLbfPerIn_N_per_m, 175.126835246476, 1e-9);
  EXPECT_NEAR(kMph_mps, 0.44704, kRoundingTolerance);
}

TEST(UnitsTest, ConvertsEveryKindToSi) {
  EXPECT_NEAR(ToSi(5.3, QuantityKind::kSpeed, "kph"), 1.472222222222, 1e-9);
  EXPECT_NEAR(ToSi(10.0, QuantityKind::kSpeed, "mph"), 4.4704, kRoundingTolerance);
  EXPECT_NEAR(ToSi(53.0, QuantityKind::kLength, "cm"), 0.53, kRoundingTolerance);
  EXPECT_NEAR(ToSi(1.0, QuantityKind::kLength, "in"), 0.0254, kRoundingTolerance);
  EXPECT_NEAR(ToSi(1.0, QuantityKind::kLength, "ft"), 0.3048, kRoundingTolerance);
  EXPECT_NEAR(ToSi(110.0, QuantityKind::kStiffness, "lbf_per_in"), 19263.95187711, 1e-6);
  EXPECT_NEAR(ToSi(2.0, QuantityKind::kStiffness, "kN_per_m"), 2000.0, kRoundingTolerance);
  EXPECT_NEAR(ToSi(15.0, QuantityKind::kQuadraticStiffness, "lbf_per_in2"), 103421.4, 0.1);
  EXPECT_NEAR(ToSi(1.0, QuantityKind::kDamping, "lbf_s_per_in"), 175.126835246476, 1e-9);
  EXPECT_NEAR(ToSi(3400.0, QuantityKind::kMass, "lb"), 1542.2140580, 1e-6);
  EXPECT_NEAR(ToSi(180.0, QuantityKind::kAngle, "deg"), 3.14159265358979, 1e-12);
  EXPECT_NEAR(ToSi(820.0, QuantityKind::kTime, "ms"), 0.82, kRoundingTolerance);
  EXPECT_NEAR(ToSi(589.0, QuantityKind::kForce, "lbf"), 2620.0025313884, 1e-6);
  EXPECT_NEAR(ToSi(0.2, QuantityKind::kAcceleration, "g"), 1.96133, kRoundingTolerance);
  EXPECT_DOUBLE_EQ(ToSi(0.5, QuantityKind::kDimensionless, ""), 0.5);
  EXPECT_DOUBLE_EQ(ToSi(40.0, QuantityKind::kFrequency, "hz"), 40.0);
  EXPECT_DOUBLE_EQ(ToSi(2760.0, QuantityKind::kInertia, "kgm2"), 2760.0);
}

TEST(UnitsTest, FirstUnitIsSiAndRoundTrips) {
  for (QuantityKind kind : {QuantityKind::kLength, QuantityKind::kSpeed, QuantityKind::kStiffness,
                            QuantityKind::kForce, QuantityKind::kAngle, QuantityKind::kTime}) {
    EXPECT_DOUBLE_EQ(UnitsOf(kind).front().to_si, 1.0) << KindName(kind);
    for (const Unit& unit : UnitsOf(kind)) {
      EXPECT_NEAR(FromSi(ToSi(3.7, kind, unit.suffix), kind, unit.suffix), 3.7, 1e-12);
    }
  }
  EXPECT_EQ(SiSuffix(QuantityKind::kStiffness), "N_per_m");
}

TEST(UnitsTest, UnknownUnitNamesTheUnitsThatExist) {
  EXPECT_FALSE(ToSiFactor(QuantityKind::kStiffness, "lbf_per_ft").has_value());
  try {
    ToSi(1.0, QuantityKind::kStiffness, "lbf_per_ft");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("N_per_m, kN_per_m, lbf_per_in"), std::string::npos);
  }
}

}  // namespace
}  // namespace sideswipe::core::units
