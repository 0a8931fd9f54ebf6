// Verifies the writers: the timeseries header uses `<quantity>_<unit>` names and contains every
// recognised column of docs/measured-data.md (so a timeseries file is a valid measured-data file),
// rows convert units (g, deg/s, km/h); the summary JSON has the documented keys and the provenance
// with the resolved scene in SI.
#include "core/trajectory_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/units.h"
#include "tests/scratch_folder.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

// Values are printed with 10 significant digits.
constexpr double kPrinted = 1e-8;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST(TrajectoryIoTest, TimeseriesHasMeasuredDataColumns) {
  const std::vector<std::string> header = Split(TimeseriesCsvHeader());
  for (const char* column : {"t_s", "target_ax_g", "target_ay_g", "bullet_ax_g", "bullet_ay_g",
                             "target_yaw_rate_dps", "bullet_yaw_rate_dps", "target_vx_kph",
                             "bullet_vx_kph", "contact_fn_N", "contact_ft_N", "contact_s_m"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
}

TEST(TrajectoryIoTest, WritesConvertedRows) {
  const fs::path dir = sideswipe::testing::FreshScratchFolder("trajectory_io");
  Trajectory t;
  t.model = "spring";
  Sample s;
  s.t_s = 0.25;
  s.target.ax_mps2 = units::kG_mps2 * 0.2;
  s.target.r_radps = units::kDeg_rad * 3.0;
  s.bullet.u_mps = 5.3 / 3.6;
  s.contact.normal_force_N = 1234.5;
  s.contact.state = ContactState::kStuck;
  t.samples = {Sample{}, s};
  WriteTimeseriesCsv(dir / "ts.csv", t);
  std::ifstream in(dir / "ts.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("#")) lines.push_back(line);
  }
  ASSERT_EQ(lines.size(), 3u);
  const std::vector<std::string> header = Split(lines[0]);
  const std::vector<std::string> row = Split(lines[2]);
  ASSERT_EQ(header.size(), row.size());
  auto value = [&](const std::string& column) {
    const auto at = std::find(header.begin(), header.end(), column) - header.begin();
    return std::stod(row.at(static_cast<std::size_t>(at)));
  };
  EXPECT_NEAR(value("t_s"), 0.25, kPrinted);
  EXPECT_NEAR(value("target_ax_g"), 0.2, kPrinted);
  EXPECT_NEAR(value("target_yaw_rate_dps"), 3.0, kPrinted);
  EXPECT_NEAR(value("bullet_vx_kph"), 5.3, kPrinted);
  EXPECT_NEAR(value("contact_fn_N"), 1234.5, kPrinted);
  EXPECT_NEAR(value("contact_state_enum"), 2.0, kPrinted);
  fs::remove_all(dir);
}

TEST(TrajectoryIoTest, TheApproachComesFirstAndTheSummaryGivesItsStart) {
  // Two approach samples at t = -0.002 and -0.001 s, then the run from first contact: one time
  // grid in the file, and summary.json's approach names where the run started.
  const fs::path dir = sideswipe::testing::FreshScratchFolder("trajectory_io_approach");
  Trajectory t;
  t.model = "spring";
  Sample a0, a1, s0;
  a0.t_s = -0.002;
  a0.bullet.x_m = -3.0;
  a0.bullet.u_mps = 20.0;
  a0.bullet.psi_rad = 0.1;
  a1.t_s = -0.001;
  t.approach = {a0, a1};
  t.samples = {s0};
  WriteTimeseriesCsv(dir / "ts.csv", t);
  std::ifstream in(dir / "ts.csv");
  std::vector<double> times;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("#") || line.starts_with("t_s")) continue;
    times.push_back(std::stod(Split(line).at(0)));
  }
  EXPECT_EQ(times, (std::vector<double>{-0.002, -0.001, 0.0}));
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(Summary{}, Scenario{}, t, "test"));
  EXPECT_DOUBLE_EQ(j["approach"]["start_s"].get<double>(), -0.002);
  EXPECT_DOUBLE_EQ(j["approach"]["bullet"]["x_m"].get<double>(), -3.0);
  EXPECT_NEAR(j["approach"]["bullet"]["speed_kph"].get<double>(), 72.0, 1e-12);
  EXPECT_NEAR(j["approach"]["bullet"]["heading_deg"].get<double>(), 0.1 / units::kDeg_rad, 1e-12);
  t.approach.clear();
  EXPECT_TRUE(
      nlohmann::json::parse(SummaryJson(Summary{}, Scenario{}, t, "test"))["approach"].is_null());
  fs::remove_all(dir);
}

TEST(TrajectoryIoTest, SummaryJsonKeys) {
  Scenario scenario;
  scenario.id = "X1";
  scenario.impact.approach_speed_mps = 1.5;
  scenario.measured.peak_ax_g = 0.2;
  Summary summary;
  summary.target.peak_ax_mps2 = units::kG_mps2 * 0.21;
  summary.target.delta_v_mps = 1.0;
  summary.contact.damage_length_m = 0.7;
  Trajectory t;
  t.model = "spring";
  t.events.push_back({0.8, "contact sticks"});
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(summary, scenario, t, "0.1.0+test"));
  for (const char* key : {"peak_ax_g", "peak_ay_g", "peak_ay_opposite_g", "delta_v_kph",
                          "delta_v_end_kph", "delta_v_peak_kph"}) {
    EXPECT_TRUE(j["target"].contains(key)) << key;
  }
  EXPECT_TRUE(j["bullet"].contains("peak_ax_g"));
  EXPECT_TRUE(j["bullet"].contains("delta_v_kph"));
  for (const char* key :
       {"time_to_common_velocity_s", "duration_s", "separated", "sliding_distance_m",
        "damage_length_m", "peak_normal_force_N", "max_crush_m"}) {
    EXPECT_TRUE(j["contact"].contains(key)) << key;
  }
  EXPECT_NEAR(j["target"]["peak_ax_g"].get<double>(), 0.21, 1e-12);
  EXPECT_NEAR(j["target"]["delta_v_kph"].get<double>(), 3.6, 1e-12);
  EXPECT_TRUE(j.contains("end_reason"));
  EXPECT_EQ(j["events"][0]["what"], "contact sticks");
  EXPECT_EQ(j["provenance"]["version"], "0.1.0+test");
  EXPECT_DOUBLE_EQ(j["provenance"]["scene"]["impact"]["approach_speed_mps"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["provenance"]["scene"]["tires"]["mu"].get<double>(), 0.6);  // default filled
  EXPECT_TRUE(j["provenance"]["scene"]["measured"]["crush_depth_m"].is_null());
}

}  // namespace
}  // namespace sideswipe::core
