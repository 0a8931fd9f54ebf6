// The Python module `sideswipe` (docs/python.md): load_scene, simulate, tune, sweep, reconstruct
// and diagnose, each a thin call of the library function the matching CLI command calls
// (core::LoadScenario, studies::RunScene, studies::TuneModel, studies::SweepSpeedForAngle,
// studies::Reconstruct, diagnose::Diagnose), never a second implementation. The summary is the
// summary.json document of core::SummaryJson read into a dict, so it equals the CLI's file. The
// GIL is released while a model or a study runs, so Python threads run models side by side.
// core::InputError becomes ValueError and core::ModelError RuntimeError, with the CLI's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/trajectory_io.h"
#include "core/units.h"
#include "diagnose/diagnosis.h"
#include "diagnose/measured_case.h"
#include "models/model_kind.h"
#include "python/set_values.h"
#include "report/diagnosis_files.h"
#include "report/reconstruction_tables.h"
#include "studies/model_tuning.h"
#include "studies/reconstruction.h"
#include "studies/scene_run.h"
#include "studies/speed_for_angle.h"

#ifndef SIDESWIPE_VERSION
#define SIDESWIPE_VERSION "unknown"
#endif

namespace sideswipe::python {
namespace {

namespace py = pybind11;
using core::units::kDeg_rad;
using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;

/// A loaded scene: the validated Scenario and what it was loaded from (diagnose reloads the
/// scene with its measured case through diagnose::LoadMeasuredCase).
struct Scene {
  std::string path;
  std::vector<std::string> sets;
  core::Scenario scenario;
};

/// One simulate() result; summary and timeseries are built when read.
struct Result {
  studies::SceneRun run;
};

/// A JSON document of the library as Python objects (dict, list, float, ...).
py::object FromJson(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

Scene LoadScene(const std::string& path, const py::dict& sets) {
  Scene scene{path, SetTexts(sets), {}};
  {
    py::gil_scoped_release release;
    scene.scenario = core::LoadScenario(path, scene.sets);
  }
  return scene;
}

Result Simulate(const Scene& scene, const std::string& model) {
  const models::ModelKind kind = models::ParseModelKind(model, "model");
  py::gil_scoped_release release;
  return Result{studies::RunScene(scene.scenario, kind)};
}

/// The columns of timeseries.csv: the approach (t < 0), then the run from first contact.
py::dict Timeseries(const Result& result) {
  const core::Trajectory& t = result.run.trajectory;
  const std::size_t n = t.approach.size() + t.samples.size();
  py::dict out;
  for (const core::TimeseriesColumn& column : core::TimeseriesColumns()) {
    py::array_t<double> values(static_cast<py::ssize_t>(n));
    double* data = values.mutable_data();
    for (std::size_t i = 0; i < n; ++i) {
      data[i] =
          column.value(i < t.approach.size() ? t.approach[i] : t.samples[i - t.approach.size()]);
    }
    out[py::str(column.name)] = std::move(values);
  }
  return out;
}

py::dict Tune(const Scene& scene, const std::string& model, double k_min_lbf_per_in,
              double k_max_lbf_per_in) {
  studies::ModelTuneOptions options;
  options.model = models::ParseModelKind(model, "model");
  if (!(k_min_lbf_per_in > 0.0) || !(k_max_lbf_per_in > k_min_lbf_per_in)) {
    throw core::InputError(
        "k_min_lbf_per_in/k_max_lbf_per_in",
        std::to_string(k_min_lbf_per_in) + "/" + std::to_string(k_max_lbf_per_in),
        "0 < k_min < k_max");
  }
  options.k_min_N_per_m = k_min_lbf_per_in * kLbfPerIn_N_per_m;
  options.k_max_N_per_m = k_max_lbf_per_in * kLbfPerIn_N_per_m;
  studies::ModelTuneResult r;
  {
    py::gil_scoped_release release;
    core::Trajectory scratch;
    r = studies::TuneModel(scene.scenario, options, scratch);
  }
  const bool smac = options.model == models::ModelKind::kSmac;
  // spring and scene3d tune k (shown in lbf/in, as the CLI does), smac a scale on both Kv.
  const double scale = smac ? 1.0 : kLbfPerIn_N_per_m;
  py::dict out;
  out["model"] = models::ModelName(options.model);
  out["tuned"] = studies::TunedParameterName(options.model);
  out["value"] = r.value / scale;
  out["value_lo"] = r.value_lo / scale;
  out["value_hi"] = r.value_hi / scale;
  out["bracketed"] = r.bracketed();
  out["measure_m"] = r.measure_m;
  out["target_m"] = r.target_m;
  out["iterations"] = r.iterations;
  if (smac) {
    out["bullet_kv_N_per_m2"] = r.bullet_kv_N_per_m2;
    out["target_kv_N_per_m2"] = r.target_kv_N_per_m2;
    out["half_ray_width_m"] = r.half_ray_width_m;
  } else {
    out["k_N_per_m"] = r.value;
  }
  return out;
}

py::dict Sweep(const Scene& scene, const std::string& angles, bool tune, const std::string& model,
               double speed_min_kph, double speed_max_kph) {
  studies::SweepOptions options;
  options.solve.model = models::ParseModelKind(model, "model");
  options.angles = studies::ParseAngleRange(angles, "angles");
  options.tune_first = tune;
  if (!(speed_min_kph > 0.0) || !(speed_max_kph > speed_min_kph)) {
    throw core::InputError("speed_min_kph/speed_max_kph",
                           std::to_string(speed_min_kph) + "/" + std::to_string(speed_max_kph),
                           "0 < min < max");
  }
  options.solve.speed_min_mps = speed_min_kph * kKph_mps;
  options.solve.speed_max_mps = speed_max_kph * kKph_mps;
  studies::SpeedAngleFamily family;
  {
    py::gil_scoped_release release;
    family = studies::SweepSpeedForAngle(scene.scenario, options);
  }
  std::vector<double> angle_deg, approach_kph, closing_kph, sliding_m, lo_kph, hi_kph;
  std::vector<bool> solved;
  std::vector<int> evaluations;
  std::vector<std::string> notes;
  for (const studies::SpeedSolution& p : family.points) {
    angle_deg.push_back(p.approach_angle_rad / kDeg_rad);
    approach_kph.push_back(p.approach_speed_mps / kKph_mps);
    closing_kph.push_back(p.closing_speed_mps / kKph_mps);
    sliding_m.push_back(p.sliding_distance_m);
    lo_kph.push_back(p.speed_lo_mps / kKph_mps);
    hi_kph.push_back(p.speed_hi_mps / kKph_mps);
    solved.push_back(p.solved);
    evaluations.push_back(p.evaluations);
    notes.push_back(p.note);
  }
  py::dict points;
  points["angle_deg"] = py::array(py::cast(angle_deg));
  points["approach_speed_kph"] = py::array(py::cast(approach_kph));
  points["closing_speed_kph"] = py::array(py::cast(closing_kph));
  points["sliding_distance_m"] = py::array(py::cast(sliding_m));
  points["speed_lo_kph"] = py::array(py::cast(lo_kph));
  points["speed_hi_kph"] = py::array(py::cast(hi_kph));
  points["solved"] = py::array(py::cast(solved));
  points["evaluations"] = py::array(py::cast(evaluations));
  points["note"] = py::cast(notes);
  py::dict out;
  out["scene_id"] = family.scene_id;
  out["model"] = models::ModelName(family.model);
  out["k_lbf_per_in"] = family.k_N_per_m / kLbfPerIn_N_per_m;
  out["kv_scale"] = family.kv_scale;
  out["k_tuned"] = family.k_tuned;
  out["target_sliding_m"] = family.target_sliding_m;
  out["scene_angle_deg"] = family.scene_angle_rad / kDeg_rad;
  out["scene_speed_kph"] = family.scene_speed_mps / kKph_mps;
  out["evaluations"] = family.evaluations;
  out["points"] = points;
  return out;
}

py::dict PercentileDict(const studies::Percentiles& p, double scale) {
  py::dict out;
  out["p5"] = p.p5 / scale;
  out["p50"] = p.p50 / scale;
  out["p95"] = p.p95 / scale;
  return out;
}

py::dict Reconstruct(const Scene& scene, int samples, std::uint64_t seed, int threads,
                     const std::string& model) {
  studies::ReconstructOptions options;
  options.solve.model = models::ParseModelKind(model, "model");
  options.samples = samples;
  options.seed = seed;
  options.threads = threads;
  options.Validate();
  studies::ReconstructResult r;
  {
    py::gil_scoped_release release;
    r = studies::Reconstruct(scene.scenario, options);
  }
  // Every sample's inputs and results, SI, units in the names.
  const std::pair<const char*, double studies::ReconstructSample::*> fields[] = {
      {"k_N_per_m", &studies::ReconstructSample::k_N_per_m},
      {"angle_rad", &studies::ReconstructSample::angle_rad},
      {"mu_slide", &studies::ReconstructSample::mu_slide},
      {"mu_tire", &studies::ReconstructSample::mu_tire},
      {"bullet_mass_kg", &studies::ReconstructSample::bullet_mass_kg},
      {"target_mass_kg", &studies::ReconstructSample::target_mass_kg},
      {"bullet_yaw_inertia_kgm2", &studies::ReconstructSample::bullet_yaw_inertia_kgm2},
      {"target_yaw_inertia_kgm2", &studies::ReconstructSample::target_yaw_inertia_kgm2},
      {"contact_point_x_m", &studies::ReconstructSample::contact_point_x_m},
      {"patch_width_m", &studies::ReconstructSample::patch_width_m},
      {"approach_speed_mps", &studies::ReconstructSample::approach_speed_mps},
      {"closing_speed_mps", &studies::ReconstructSample::closing_speed_mps},
      {"target_delta_v_mps", &studies::ReconstructSample::target_delta_v_mps},
      {"peak_target_ax_mps2", &studies::ReconstructSample::peak_target_ax_mps2},
  };
  py::dict columns;
  for (const auto& field : fields) {
    std::vector<double> values;
    for (const studies::ReconstructSample& s : r.samples) values.push_back(s.*(field.second));
    columns[field.first] = py::array(py::cast(values));
  }
  std::vector<bool> solved;
  for (const studies::ReconstructSample& s : r.samples) solved.push_back(s.solved);
  columns["solved"] = py::array(py::cast(solved));
  py::dict out;
  out["scene_id"] = r.scene_id;
  out["model"] = models::ModelName(options.solve.model);
  out["damage_length_m"] = r.damage_length_m;
  out["samples"] = static_cast<int>(r.samples.size());
  out["solved"] = r.solved;
  out["evaluations"] = r.evaluations;
  out["closing_speed_kph"] = PercentileDict(r.closing_speed_mps, kKph_mps);
  out["target_delta_v_kph"] = PercentileDict(r.target_delta_v_mps, kKph_mps);
  out["peak_target_ax_g"] = PercentileDict(r.peak_target_ax_mps2, kG_mps2);
  out["sample_values"] = columns;
  out["markdown"] = report::ReconstructMarkdown(r);
  return out;
}

py::object Diagnose(const Scene& scene, const std::string& measured, int max_rounds,
                    const std::string& model, bool parallel, bool discover) {
  if (max_rounds < 1) {
    throw core::InputError("max_rounds", std::to_string(max_rounds), "at least 1");
  }
  diagnose::DiagnoseOptions options;
  options.max_rounds = max_rounds;
  options.parallel = parallel;
  options.model = models::ParseModelKind(model, "model");
  options.discover = discover;
  std::string json;
  {
    py::gil_scoped_release release;
    const diagnose::MeasuredCase measured_case =
        diagnose::LoadMeasuredCase(scene.path, measured, scene.sets);
    json = report::DiagnosisJson(diagnose::Diagnose(measured_case, options));
  }
  return FromJson(json);
}

}  // namespace
}  // namespace sideswipe::python

PYBIND11_MODULE(sideswipe, m) {
  namespace py = pybind11;
  using namespace sideswipe;
  using namespace sideswipe::python;
  m.doc() =
      "sideswipe: low-speed sideswipe collision models (planar spring, crush, 3-D scene, "
      "impulse), their studies and the diagnosis workflow (docs/python.md).";
  m.attr("__version__") = SIDESWIPE_VERSION;
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const core::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const core::ModelError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<Scene>(m, "Scene", "A validated scene (the scene file, its vehicles, the set values).")
      .def_property_readonly("id", [](const Scene& s) { return s.scenario.id; })
      .def_property_readonly("path", [](const Scene& s) { return s.path; })
      .def_property_readonly(
          "sets", [](const Scene& s) { return s.sets; }, "The set values as --set texts.")
      .def_property_readonly(
          "resolved",
          [](const Scene& s) { return FromJson(core::ResolvedScenarioJson(s.scenario)); },
          "The resolved scene in SI (summary.json's provenance.scene).")
      .def("__repr__", [](const Scene& s) {
        return "<sideswipe.Scene " + s.scenario.id + " from " + s.path + ">";
      });

  py::class_<Result>(m, "Result", "One run: its summary and time history.")
      .def_property_readonly("model", [](const Result& r) { return r.run.trajectory.model; })
      .def_property_readonly(
          "summary",
          [](const Result& r) {
            return FromJson(core::SummaryJson(r.run.summary, r.run.scenario, r.run.trajectory,
                                              SIDESWIPE_VERSION));
          },
          "The summary.json document as a dict.")
      .def_property_readonly("timeseries", &Timeseries,
                             "The time history: numpy arrays named as timeseries.csv's columns.")
      .def("__repr__", [](const Result& r) {
        return "<sideswipe.Result " + r.run.scenario.id + " " + r.run.trajectory.model + ", " +
               std::to_string(r.run.trajectory.samples.size()) + " samples>";
      });

  m.def("load_scene", &LoadScene, py::arg("path"), py::arg("set") = py::dict(),
        "Loads the scene TOML file at path (its vehicle files relative to it); set maps scene keys "
        "to values as --set takes them. Bad input raises ValueError.");
  m.def("simulate", &Simulate, py::arg("scene"), py::arg("model") = "spring",
        "Runs scene with model (spring, smac, scene3d, impulse). A run that cannot finish raises "
        "RuntimeError.");
  m.def("tune", &Tune, py::arg("scene"), py::arg("model") = "spring",
        py::arg("k_min_lbf_per_in") = 20.0, py::arg("k_max_lbf_per_in") = 400.0,
        "The stiffness (smac: Kv scale) that reproduces the measured damage, as `sideswipe tune`.");
  m.def("sweep", &Sweep, py::arg("scene"), py::arg("angles") = "5:30:1", py::arg("tune") = false,
        py::arg("model") = "spring", py::arg("speed_min_kph") = 0.5,
        py::arg("speed_max_kph") = 60.0,
        "The approach speed per angle that reproduces the measured damage, as `sideswipe sweep`.");
  m.def("reconstruct", &Reconstruct, py::arg("scene"), py::arg("samples") = 1000,
        py::arg("seed") = 1, py::arg("threads") = 2, py::arg("model") = "spring",
        "Monte Carlo interval of the closing speed, as `sideswipe reconstruct`.");
  m.def("diagnose", &Diagnose, py::arg("scene"), py::arg("measured") = "",
        py::arg("max_rounds") = 3, py::arg("model") = "spring", py::arg("parallel") = true,
        py::arg("discover") = true,
        "The discrepancy workflow on the scene's measured case (and the measured CSV when given); "
        "returns the diagnosis.json document.");
}
