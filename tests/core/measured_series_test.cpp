// Verifies the measured-data CSV reader against docs/measured-data.md: comments, any subset and
// order of columns, uneven sampling, missing samples, SI conversion, unknown columns ignored with a
// warning, and errors that name the file, line, column and value.
#include "core/measured_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

constexpr double kExact = 1e-12;  // conversions are single multiplications

TEST(MeasuredSeries, ReadsAnySubsetInAnyOrderWithCommentsAndGaps) {
  const std::string text =
      "# test O3, 1 kHz, 40 Hz low-pass\n"
      "target_vx_kph, t_s ,target_ax_g,strain_gauge_V\n"
      "0.0,-0.002,0.001,3\n"
      "0.5,0.000,,3\n"
      "# a comment between rows\n"
      "1.0,0.0015,0.2,3\n";
  const MeasuredSeries m = ParseMeasuredCsv(text, "case.csv");
  ASSERT_EQ(m.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(m.t_s[0], -0.002);
  EXPECT_DOUBLE_EQ(m.t_s[2], 0.0015);  // uneven sampling is allowed
  ASSERT_TRUE(m.Has(MeasuredChannel::kTargetAx));
  EXPECT_NEAR(m.Of(MeasuredChannel::kTargetAx)[2], 0.2 * 9.80665, kExact);
  EXPECT_TRUE(std::isnan(m.Of(MeasuredChannel::kTargetAx)[1]));  // empty field: missing sample
  EXPECT_NEAR(m.Of(MeasuredChannel::kTargetVx)[2], 1.0 / 3.6, kExact);
  EXPECT_FALSE(m.Has(MeasuredChannel::kContactFn));
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("strain_gauge_V"), std::string::npos);
}

void ExpectError(const std::string& text, const std::string& fragment) {
  try {
    ParseMeasuredCsv(text, "bad.csv");
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.csv"), std::string::npos) << e.what();
  }
}

TEST(MeasuredSeries, RejectsMalformedInputNamingLineColumnAndValue) {
  ExpectError("target_ax_g\n0.1\n0.2\n", "t_s column");
  ExpectError("t_s,target_ax_g\n0,0.1\n0.001,abc\n", "bad.csv:3: target_ax_g: got 'abc'");
  ExpectError("t_s,target_ax_g\n0,0.1\n0.001\n", "bad.csv:3: row: got 1 fields");
  ExpectError("t_s,target_ax_g\n0,0.1\n0,0.2\n", "a time after the previous sample");
  ExpectError("t_s,target_ax_g\n0,0.1\n0.001,nan\n", "a finite number");
  ExpectError("t_s,t_s\n0,0\n", "each column once");
  ExpectError("# only comments\n", "no header line");
  ExpectError("t_s,target_ax_g\n0,0.1\n", "at least two samples");
}

// A record of more rows than kMaxMeasuredRows is refused at the first row past the bound, with
// the bound in the message (the diagnosis's work grows with the rows).
TEST(MeasuredSeries, RowCountIsBounded) {
  std::string csv = "t_s,target_ax_g\n";
  csv.reserve(csv.size() + (kMaxMeasuredRows + 2) * 12);
  for (std::size_t i = 0; i <= kMaxMeasuredRows; ++i) {
    csv += std::to_string(i) + ",0.1\n";
  }
  try {
    ParseMeasuredCsv(csv, "big.csv");
    FAIL() << "a record of " << kMaxMeasuredRows + 1 << " rows was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 1000000 samples"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("big.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sideswipe::core
