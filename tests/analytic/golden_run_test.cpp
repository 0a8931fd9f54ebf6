// Verifies that the planar model still produces the committed reference runs of O3 and M4
// (tests/analytic/golden/*.csv, written by scripts/regenerate-golden): the summary keys and a
// 50 ms subsample of target a_x, bullet speed, normal force and contact position. A change here is
// a change of the model's results: regenerate only on purpose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "analytic/planar_model.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using core::units::kG_mps2;
using core::units::kKph_mps;
// Same code and data: only compiler and optimisation level may move the last digits, and the
// golden values carry 10 significant digits.
constexpr double kRelativeTolerance = 1e-6;

std::map<std::string, double> ReadGolden(const std::string& id) {
  std::ifstream in(std::string(SIDESWIPE_SOURCE_DIR) + "/tests/analytic/golden/" + id + ".csv");
  std::map<std::string, double> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    values[line.substr(0, comma)] = std::stod(line.substr(comma + 1));
  }
  return values;
}

void CheckGolden(const std::string& id) {
  const std::map<std::string, double> golden = ReadGolden(id);
  ASSERT_GT(golden.size(), 100u) << id << ": golden file missing or short";
  const core::Scenario sc = sideswipe::testing::LoadTest(id);
  const core::Trajectory t = SimulatePlanar(sc);
  const core::Summary s = core::Summarize(t, sc);
  std::map<std::string, double> actual = {
      {"target.peak_ax_g", s.target.peak_ax_mps2 / kG_mps2},
      {"target.delta_v_kph", s.target.delta_v_mps / kKph_mps},
      {"target.delta_v_end_kph", s.target.delta_v_end_mps / kKph_mps},
      {"bullet.peak_ax_g", s.bullet.peak_ax_mps2 / kG_mps2},
      {"bullet.delta_v_kph", s.bullet.delta_v_mps / kKph_mps},
      {"contact.time_to_common_velocity_s", s.contact.time_to_common_velocity_s},
      {"contact.duration_s", s.contact.duration_s},
      {"contact.sliding_distance_m", s.contact.sliding_distance_m},
      {"contact.peak_normal_force_N", s.contact.peak_normal_force_N}};
  // Column scale for the time-history values, so that values near zero compare absolutely.
  std::map<std::string, double> scale;
  for (const auto& [key, value] : golden) {
    const std::string column = key.substr(0, key.find('@'));
    scale[column] = std::max(scale[column], std::abs(value));
  }
  for (std::size_t i = 0; i < t.samples.size(); i += 50) {
    const core::Sample& smp = t.samples[i];
    char at[16];
    std::snprintf(at, sizeof at, "@%.3f", smp.t_s);
    actual[std::string("target_ax_g") + at] = smp.target.ax_mps2 / kG_mps2;
    actual[std::string("bullet_vx_kph") + at] = smp.bullet.u_mps / kKph_mps;
    actual[std::string("contact_fn_N") + at] = smp.contact.normal_force_N;
    actual[std::string("contact_s_m") + at] = smp.contact.position_m;
  }
  for (const auto& [key, expected] : golden) {
    const auto found = actual.find(key);
    ASSERT_NE(found, actual.end()) << id << ": the run no longer produces " << key;
    const std::string column = key.substr(0, key.find('@'));
    const double tolerance = kRelativeTolerance * std::max(std::abs(expected), scale[column]);
    EXPECT_NEAR(found->second, expected, tolerance) << id << " " << key;
  }
}

TEST(GoldenRun, O3MatchesItsReference) { CheckGolden("O3"); }
TEST(GoldenRun, M4MatchesItsReference) { CheckGolden("M4"); }

}  // namespace
}  // namespace sideswipe::analytic
