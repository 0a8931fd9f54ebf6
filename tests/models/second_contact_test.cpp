// Second contacts (docs/model.md "Contact episodes") on the scene built for them,
// data/contacts/second_contact.toml: a steep cut-in spins the struck car back into the striker.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.h"
#include "core/physics_checks.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"

namespace sideswipe::models {
namespace {

core::Scenario Scene(const std::vector<std::string>& set = {}) {
  return core::LoadScenario(
      std::string(SIDESWIPE_SOURCE_DIR) + "/data/contacts/second_contact.toml", set);
}

TEST(SecondContact, SpringAndCrushModelsReportEachEpisodeInTimeOrder) {
  const core::Scenario s = Scene();
  for (const ModelKind kind : {ModelKind::kSpring, ModelKind::kSmac}) {
    SCOPED_TRACE(ModelName(kind));
    core::Trajectory t;
    models::Run(s, kind, t);
    ASSERT_GE(t.contacts.size(), 2u);
    EXPECT_EQ(t.contacts[0].corner, "bullet right front");
    EXPECT_EQ(t.contacts[0].side, "target left");
    EXPECT_EQ(t.contacts[0].start_s, 0.0);
    bool struck_car_corner = false;
    for (std::size_t i = 0; i < t.contacts.size(); ++i) {
      const core::ContactEpisode& ep = t.contacts[i];
      if (i > 0) {
        EXPECT_GE(ep.start_s, t.contacts[i - 1].start_s);
      }
      EXPECT_GE(ep.end_s, ep.start_s);
      EXPECT_TRUE(ep.applied);
      EXPECT_GT(ep.damage_length_m, 0.0);
      struck_car_corner = struck_car_corner || ep.corner.rfind("target", 0) == 0;
    }
    // The spin brings one of the Civic's corners into the Camry.
    EXPECT_TRUE(struck_car_corner);
    for (const core::PhysicsCheck& c : core::PhysicsChecks(t, s)) {
      EXPECT_TRUE(c.passed) << c.name << " " << c.value << " > " << c.bound;
    }
  }
}

TEST(SecondContact, TheSpringModelMeetsTheStruckCarsRearCornerAtOnce) {
  // Cut in behind the Civic's CG at 12 deg, the push turns its rear into the Camry's right side
  // within 0.1 s: the shallow sideswipe's second contact.
  core::Trajectory t;
  models::Run(Scene(), ModelKind::kSpring, t);
  ASSERT_GE(t.contacts.size(), 2u);
  EXPECT_EQ(t.contacts[1].corner, "target left rear");
  EXPECT_EQ(t.contacts[1].side, "bullet right");
  EXPECT_LT(t.contacts[1].start_s, 0.2);
  EXPECT_FALSE(t.contacts[1].struck_is_target);
}

TEST(SecondContact, TheImpulseModelStopsNamingTheCorner) {
  core::Trajectory t;
  try {
    models::Run(Scene(), ModelKind::kImpulse, t);
    FAIL() << "the impulse model has no law for a second contact";
  } catch (const core::ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("second contact at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("target's left rear corner"), std::string::npos) << what;
  }
}

TEST(SecondContact, TheThreeDSceneListsTheSecondContactItCannotApply) {
  // The 3-D scene has no law beside its striking corner: the Civic's rear corner, which the
  // planar models meet within 0.1 s, is listed as not applied, and a check fails.
  const core::Scenario s = Scene({"tires.model=coulomb", "solver.run_to_rest=false"});
  core::Trajectory t;
  models::Run(s, ModelKind::kScene3d, t);
  ASSERT_GE(t.contacts.size(), 2u);
  EXPECT_FALSE(t.contacts[1].applied);
  EXPECT_LT(t.contacts[1].start_s, 0.2);
  EXPECT_FALSE(core::AllPassed(core::PhysicsChecks(t, s)));
}

}  // namespace
}  // namespace sideswipe::models
