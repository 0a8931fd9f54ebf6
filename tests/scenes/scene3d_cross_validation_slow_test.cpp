// Verifies the issue-5 cross-validation on all seven staged tests: the scene3d model in rigid mode
// against the planar model, same k, within the tolerances of cross_validation.h.
#include <gtest/gtest.h>

#include <string>

#include "core/scenario_loader.h"
#include "tests/scenes/cross_validation.h"

namespace sideswipe::scenes {
namespace {

class CrossValidationTest : public ::testing::TestWithParam<const char*> {};

TEST_P(CrossValidationTest, RigidScene3dMatchesPlanar) {
  const core::Scenario s =
      core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + GetParam() + ".toml");
  ExpectWithinTolerances(CrossValidate(s));
}

INSTANTIATE_TEST_SUITE_P(SevenTests, CrossValidationTest,
                         ::testing::Values("O2", "O3", "O4", "O6", "M2", "M4", "M6"));

}  // namespace
}  // namespace sideswipe::scenes
