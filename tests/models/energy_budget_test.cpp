// The energy budget and the physics checks on every shipped scene and case, with every model that
// can run it (docs/model.md "The energy budget", "Physics checks").
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/physics_checks.h"
#include "core/scenario_loader.h"
#include "core/trajectory_summary.h"
#include "models/model_run.h"

namespace sideswipe::models {
namespace {

std::vector<std::string> ShippedScenes() {
  std::vector<std::string> files;
  for (const char* id : {"M2", "M4", "M6", "O2", "O3", "O4", "O6"}) {
    files.push_back(std::string("data/tests/") + id + ".toml");
  }
  for (const char* f :
       {"data/roll/R1.toml", "data/roll/R2.toml", "data/cases/lane_change_f150_corolla.toml",
        "data/cases/light_civic_into_rav4.toml", "data/cases/overtaking_camry_civic.toml",
        "data/contacts/second_contact.toml"}) {
    files.push_back(f);
  }
  return files;
}

core::Scenario Load(const std::string& file) {
  return core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/" + file);
}

TEST(EnergyBudget, ClosesOnEveryShippedSceneAndModel) {
  // The budget's terms are measured each from the power of its own forces, the kinetic energy from
  // the state: they close to the integration's error, some 1e-8 of the kinetic energy at the
  // default tolerances, against core::kEnergyBudgetTolerance = 1e-4.
  int budgets = 0;
  for (const std::string& file : ShippedScenes()) {
    const core::Scenario s = Load(file);
    for (const ModelKind kind :
         {ModelKind::kSpring, ModelKind::kSmac, ModelKind::kImpulse, ModelKind::kScene3d}) {
      SCOPED_TRACE(file + " " + ModelName(kind));
      core::Trajectory t;
      try {
        models::Run(s, kind, t);
      } catch (const core::InputError&) {
        continue;  // a model the scene cannot run (no [smac], brush tires in the 3-D scene)
      } catch (const core::ModelError& e) {
        // Only the impulse model may stop, at a second contact it has no law for.
        EXPECT_EQ(kind, ModelKind::kImpulse) << e.what();
        EXPECT_NE(std::string(e.what()).find("second contact"), std::string::npos);
        continue;
      }
      ASSERT_TRUE(t.energy.has_value());
      const core::EnergyBudget& e = *t.energy;
      EXPECT_GT(e.kinetic_before_J, 0.0);
      if (!e.closed_by_remainder) {
        EXPECT_LE(std::abs(e.Residual_J()), core::kEnergyBudgetTolerance * e.kinetic_before_J);
        ++budgets;
      }
      // A contact never gives the cars energy (the 3-D scene's contact term is measured too).
      EXPECT_GE(e.contact_J, -core::kEnergyBudgetTolerance * e.kinetic_before_J);
    }
  }
  // 7 staged tests x 3 planar models, the roll scenes x 2 (no [smac]), the cases and the
  // second-contact scene x 2 (the impulse model stops at their second contacts).
  EXPECT_GE(budgets, 33);
}

TEST(EnergyBudget, SpringContactStoresNothingOnceApartAndTheTiresTakeTheRest) {
  // O3 ends apart, the cars at rest or rolling free: the elastic contact has given its energy
  // back, so what the cars lost went to the contact's friction and the tires.
  core::Trajectory t;
  const core::Scenario s = Load("data/tests/O3.toml");
  models::Run(s, ModelKind::kSpring, t);
  ASSERT_TRUE(t.energy.has_value());
  EXPECT_NEAR(t.energy->stored_J, 0.0, 1e-9);
  EXPECT_GT(t.energy->contact_J, 0.0);
  EXPECT_GT(t.energy->tires_J, 0.0);
  EXPECT_EQ(t.energy->other_J, 0.0);
}

TEST(PhysicsChecks, EveryStagedTestPassesItsMomentumBound) {
  // The paper's tests are single sideswipes into a parked car: each first contact's delta-V up to
  // common velocity lies below full rebound, 2 m_b/(m_b + m_t) times the closing speed.
  for (const char* id : {"M2", "M4", "M6", "O2", "O3", "O4", "O6"}) {
    SCOPED_TRACE(id);
    const core::Scenario s = Load(std::string("data/tests/") + id + ".toml");
    for (const ModelKind kind : {ModelKind::kSpring, ModelKind::kSmac}) {
      core::Trajectory t;
      models::Run(s, kind, t);
      ASSERT_EQ(t.contacts.size(), 1u) << ModelName(kind);
      const std::vector<core::PhysicsCheck> checks = core::PhysicsChecks(t, s);
      for (const core::PhysicsCheck& c : checks) {
        EXPECT_TRUE(c.passed) << c.name << " " << c.value << " > " << c.bound;
      }
    }
  }
}

TEST(PhysicsChecks, TheImpulseRunOutBringsTheCornerBackOnTheOrdinaryTests) {
  // The impulse model ends the contact at t = 0; on O3 the struck car's slide lets the striking
  // corner, still moving into the side, come back 0.1 m deep: the contact went on, which the
  // check says (the spring model's contact on O3 lasts seconds).
  core::Trajectory t;
  const core::Scenario s = Load("data/tests/O3.toml");
  models::Run(s, ModelKind::kImpulse, t);
  const std::vector<core::PhysicsCheck> checks = core::PhysicsChecks(t, s);
  bool found = false;
  for (const core::PhysicsCheck& c : checks) {
    if (c.name != "impulse_contact_ends") continue;
    found = true;
    EXPECT_FALSE(c.passed);
    EXPECT_GT(c.value, 0.05);
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace sideswipe::models
