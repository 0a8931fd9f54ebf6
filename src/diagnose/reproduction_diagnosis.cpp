// The diagnosis cases of `reproduce` (see reproduction_diagnosis.h).
#include "diagnose/reproduction_diagnosis.h"

#include <chrono>
#include <exception>

#include "core/measured_series.h"
#include "diagnose/measured_case.h"
#include "diagnose/synthetic_data.h"
#include "models/model_run.h"

namespace sideswipe::diagnose {
namespace {

/// Seed of the Bullet suspension case's noise.
constexpr std::uint64_t kSuspensionSeed = 171;

const core::Scenario* FindScene(const std::vector<studies::SceneRun>& runs, const std::string& id) {
  for (const studies::SceneRun& run : runs) {
    if (run.scenario.id == id) return &run.scenario;
  }
  return nullptr;
}

CaseDiagnosis DiagnoseSuspension(const core::Scenario& scene) {
  CaseDiagnosis d;
  d.id = scene.id;
  try {
    MeasuredCase measured;
    measured.scenario = scene;
    measured.scenario.scene3d.mode = core::Scene3dParams::Mode::kSuspension;
    const core::Trajectory bullet = models::Run(measured.scenario, models::ModelKind::kScene3d);
    SynthOptions o;
    o.seed = kSuspensionSeed;
    measured.series = core::ParseMeasuredCsv(
        MeasuredCsvFromTrajectory(bullet, measured.scenario, o, "Bullet suspension"),
        "bullet_suspension.csv");
    d.result = Diagnose(measured);
  } catch (const std::exception& e) {
    d.error = e.what();
  }
  return d;
}

}  // namespace

const std::vector<GeneratedCase>& ReproductionGeneratedCases() {
  static const std::vector<GeneratedCase> kCases = {
      {"O3", "rolling_resistance", {{"c_rr", 0.02}}, 101},
      {"M6", "rolling_resistance", {{"c_rr", 0.012}}, 102},
      {"O4", "contact_damping", {{"c_N_s_per_m", 2500.0}}, 103},
      {"M4", "contact_damping", {{"c_N_s_per_m", 2000.0}}, 104},
      {"O6", "progressive_stiffness", {{"k2_N_per_m2", 6e4}}, 105},
      {"M4", "progressive_stiffness", {{"k2_N_per_m2", 5e4}}, 106},
      {"M4", "contact_hysteresis", {{"ku_over_k", 4.0}}, 107},
      {"O6", "contact_hysteresis", {{"ku_over_k", 3.0}}, 108},
      {"O4", "sprung_mass_compliance", {{"fs_hz", 1.5}, {"zeta_s", 0.2}}, 109},
      {"M6", "sprung_mass_compliance", {{"fs_hz", 1.8}, {"zeta_s", 0.3}}, 110},
      {"O2", "none", {}, 111, false},
      {"M2", "none", {}, 112, true},
  };
  return kCases;
}

ReproductionDiagnosis RunReproductionDiagnosis(const std::vector<studies::SceneRun>& runs) {
  const auto t0 = std::chrono::steady_clock::now();
  ReproductionDiagnosis out;
  if (const core::Scenario* scene = FindScene(runs, out.suspension_test)) {
    out.suspension = DiagnoseSuspension(*scene);
  }
  for (const studies::SceneRun& run : runs) {
    CaseDiagnosis d;
    d.id = run.scenario.id;
    try {
      MeasuredCase measured;
      measured.scenario = run.scenario;
      d.result = Diagnose(measured);
    } catch (const std::exception& e) {
      d.error = e.what();
    }
    out.paper_tests.push_back(std::move(d));
  }
  for (const GeneratedCase& g : ReproductionGeneratedCases()) {
    const core::Scenario* scene = FindScene(runs, g.test);
    if (!scene) continue;
    GeneratedDiagnosis gd;
    gd.spec = g;
    gd.diagnosis.id = g.test;
    try {
      MeasuredCase measured;
      measured.scenario = *scene;
      SynthOptions o;
      o.effect = g.effect;
      o.params = g.params;
      o.seed = g.seed;
      o.offset = g.offset;
      measured.series = core::ParseMeasuredCsv(MakeSyntheticCsv(*scene, o), "generated.csv");
      gd.diagnosis.result = Diagnose(measured);
    } catch (const std::exception& e) {
      gd.diagnosis.error = e.what();
    }
    out.generated.push_back(std::move(gd));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace sideswipe::diagnose
