// CSV and JSON writers of recorded results (see trajectory_io.h).
// CSV units: positions m, angles deg, velocities km/h, yaw rate deg/s, accelerations g, yaw
// acceleration deg/s^2, forces N; axle slip 1/0; contact state 0 open, 1 sliding, 2 stuck.
#include "core/trajectory_io.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/units.h"

namespace sideswipe::core {
namespace {

using nlohmann::json;
using units::kDeg_rad;
using units::kG_mps2;
using units::kKph_mps;

/// Significant digits of a time-history cell.
constexpr int kCellDigits = 10;
/// Size at which the time history's text goes to the file [bytes].
constexpr std::size_t kBlockBytes = 64 * 1024;

/// A time-history cell: ten significant digits.
std::string Cell(double value) {
  std::string cell;
  AppendCsvNumber(cell, value, kCellDigits);
  return cell;
}

/// The columns of timeseries.csv as cells: ten significant digits of each column's value.
const CsvTable<Sample>& TimeseriesTable() {
  static const CsvTable<Sample> table = [] {
    std::vector<CsvColumn<Sample>> columns;
    for (const TimeseriesColumn& column : TimeseriesColumns()) {
      const TimeseriesColumn::Value value = column.value;
      columns.push_back({column.name, [value](const Sample& s) { return Cell(value(s)); }});
    }
    return CsvTable<Sample>(std::move(columns));
  }();
  return table;
}

/// A number, or null when it is not finite (JSON has no NaN).
json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json Optional(const std::optional<double>& value, double scale = 1.0) {
  return value ? Number(*value / scale) : json(nullptr);
}

json VehicleJson(const VehicleParams& v) {
  return {{"name", v.name},
          {"source_file", v.source_file},
          {"mass_kg", v.mass_kg},
          {"yaw_inertia_kgm2", v.yaw_inertia_kgm2},
          {"length_m", v.length_m},
          {"width_m", v.width_m},
          {"height_m", v.height_m},
          {"wheelbase_m", v.wheelbase_m},
          {"cg_to_front_axle_m", v.cg_to_front_axle_m},
          {"cg_to_rear_axle_m", v.CgToRearAxle_m()},
          {"front_overhang_m", v.front_overhang_m},
          {"rear_overhang_m", v.RearOverhang_m()},
          {"track_front_m", v.track_front_m},
          {"track_rear_m", v.track_rear_m},
          {"cg_height_m", v.cg_height_m},
          {"roll_inertia_kgm2", v.roll_inertia_kgm2},
          {"pitch_inertia_kgm2", v.pitch_inertia_kgm2},
          {"body_height_m", v.body_height_m},
          {"ground_clearance_m", v.ground_clearance_m},
          {"wheel_radius_m", v.wheel_radius_m}};
}

const char* LawName(ForceLawSpec::Kind kind) {
  switch (kind) {
    case ForceLawSpec::Kind::kLinear:
      return "linear";
    case ForceLawSpec::Kind::kQuadratic:
      return "quadratic";
    case ForceLawSpec::Kind::kSpringDashpot:
      return "spring_dashpot";
    case ForceLawSpec::Kind::kTabulated:
      return "tabulated";
  }
  return "unknown";
}

json ScenarioJson(const Scenario& s) {
  json deflection = json::array();
  json force = json::array();
  for (const auto& [d_m, f_N] : s.contact.law.table_m_N) {
    deflection.push_back(d_m);
    force.push_back(f_N);
  }
  const MeasuredValues& m = s.measured;
  return {{"id", s.id},
          {"title", s.title},
          {"source_file", s.source_file},
          {"bullet", VehicleJson(s.bullet)},
          {"target", VehicleJson(s.target)},
          {"bullet_corner_offset_m", {s.bullet_corner_offset_m[0], s.bullet_corner_offset_m[1]}},
          {"impact",
           {{"struck_side", s.impact.struck_side == StruckSide::kLeft ? "left" : "right"},
            {"bullet_corner", s.impact.bullet_corner == StrikingEnd::kFront ? "front" : "rear"},
            {"contact_point_x_m", s.impact.contact_point_x_m},
            {"approach_angle_rad", s.impact.approach_angle_rad},
            {"approach_speed_mps", s.impact.approach_speed_mps},
            {"target_speed_mps", s.impact.target_speed_mps}}},
          {"contact",
           {{"law", LawName(s.contact.law.kind)},
            {"stiffness_N_per_m", s.contact.law.stiffness_N_per_m},
            {"quadratic_N_per_m2", s.contact.law.quadratic_N_per_m2},
            {"damping_N_s_per_m", s.contact.law.damping_N_s_per_m},
            {"table_deflection_m", deflection},
            {"table_force_N", force},
            {"mu_slide", s.contact.mu_slide}}},
          {"tires",
           {{"model", s.tires.Brush() ? "brush" : "coulomb"},
            {"mu", s.tires.mu},
            {"cornering_coefficient_per_rad", s.tires.cornering_coefficient_per_rad},
            {"relaxation_length_m", s.tires.relaxation_length_m},
            {"standstill_damping_ratio", s.tires.standstill_damping_ratio},
            {"damping_fade_speed_mps", s.tires.damping_fade_speed_mps},
            {"rolling_resistance", s.tires.rolling_resistance}}},
          {"impulse",
           {{"restitution", s.impulse.restitution},
            {"ratio_mode",
             s.impulse.ratio_mode == ImpulseParams::RatioMode::kSticking ? "sticking" : "sliding"},
            {"mu", s.impulse.Mu(s.contact.mu_slide)}}},
          {"measured",
           {{"damage_length_m", Optional(m.damage_length_m)},
            {"patch_width_m", Optional(m.patch_width_m)},
            {"duration_s", Optional(m.duration_s)},
            {"peak_ax_g", Optional(m.peak_ax_g)},
            {"peak_ay_g", Optional(m.peak_ay_g)},
            {"delta_v_mps", Optional(m.delta_v_mps)},
            {"bullet_fx_N", Optional(m.bullet_fx_N)},
            {"bullet_fy_N", Optional(m.bullet_fy_N)},
            {"target_fx_N", Optional(m.target_fx_N)},
            {"target_fy_N", Optional(m.target_fy_N)},
            {"crush_depth_m", Optional(m.crush_depth_m)}}},
          {"solver",
           {{"end_time_s", s.solver.end_time_s},
            {"rel_tolerance", s.solver.rel_tolerance},
            {"abs_tolerance", s.solver.abs_tolerance},
            {"max_step_s", s.solver.max_step_s},
            {"output_hz", s.solver.output_hz},
            {"filter_hz", s.solver.filter_hz},
            {"separation_hold_s", s.solver.separation_hold_s},
            {"max_steps", s.solver.max_steps},
            {"run_to_rest", s.solver.run_to_rest},
            {"rest_time_limit_s", s.solver.rest_time_limit_s},
            {"start_before_contact_s", s.solver.start_before_contact_s}}},
          {"scene3d",
           {{"mode", s.scene3d.mode == Scene3dParams::Mode::kRigid ? "rigid" : "suspension"},
            {"rigid_frequency_hz", s.scene3d.rigid_frequency_hz},
            {"rigid_damping_ratio", s.scene3d.rigid_damping_ratio},
            {"time_step_s", s.scene3d.time_step_s},
            {"stick_frequency_hz", s.scene3d.stick_frequency_hz},
            {"stick_damping_ratio", s.scene3d.stick_damping_ratio}}},
          {"suspension",
           {{"bullet_ride_frequency_hz", s.suspension.ride[0].frequency_hz},
            {"bullet_damping_ratio", s.suspension.ride[0].damping_ratio},
            {"target_ride_frequency_hz", s.suspension.ride[1].frequency_hz},
            {"target_damping_ratio", s.suspension.ride[1].damping_ratio},
            {"roll_centre_height_front_m", s.suspension.roll_centre_front_m},
            {"roll_centre_height_rear_m", s.suspension.roll_centre_rear_m},
            {"anti_roll_share", s.suspension.anti_roll_share}}},
          {"effects", {{"body_roll", s.effects.body_roll}}}};
}

json VehicleSummaryJson(const VehicleSummary& v) {
  return {{"peak_ax_g", Number(v.peak_ax_mps2 / kG_mps2)},
          {"peak_ay_g", Number(v.peak_ay_mps2 / kG_mps2)},
          {"peak_ay_opposite_g", Number(v.peak_ay_opposite_mps2 / kG_mps2)},
          {"peak_ax_raw_g", Number(v.peak_ax_raw_mps2 / kG_mps2)},
          {"peak_ay_raw_g", Number(v.peak_ay_raw_mps2 / kG_mps2)},
          {"peak_yaw_rate_dps", Number(v.peak_yaw_rate_radps / kDeg_rad)},
          {"peak_roll_deg", Number(v.peak_roll_rad / kDeg_rad)},
          {"delta_v_kph", Number(v.delta_v_mps / kKph_mps)},
          {"delta_v_end_kph", Number(v.delta_v_end_mps / kKph_mps)},
          {"delta_v_peak_kph", Number(v.delta_v_peak_mps / kKph_mps)},
          {"final_x_m", Number(v.final_x_m)},
          {"final_y_m", Number(v.final_y_m)},
          {"final_psi_deg", Number(v.final_psi_rad / kDeg_rad)},
          {"final_speed_kph", Number(v.final_speed_mps / kKph_mps)},
          {"rest", v.rest ? json{{"x_m", Number(v.rest->x_m)},
                                 {"y_m", Number(v.rest->y_m)},
                                 {"heading_deg", Number(v.rest->psi_rad / kDeg_rad)},
                                 {"t_s", Number(v.rest->t_s)}}
                          : json(nullptr)},
          {"max_yaw_change_deg", Number(v.max_yaw_change_rad / kDeg_rad)}};
}

}  // namespace

const std::vector<TimeseriesColumn>& TimeseriesColumns() {
  static const std::vector<TimeseriesColumn> columns = [] {
    using Vehicle = double (*)(const VehicleSample&);
    std::vector<TimeseriesColumn> out = {{"t_s", [](const Sample& s) { return s.t_s; }}};
    const std::pair<const char*, Vehicle> vehicle_columns[] = {
        {"x_m", [](const VehicleSample& v) { return v.x_m; }},
        {"y_m", [](const VehicleSample& v) { return v.y_m; }},
        {"psi_deg", [](const VehicleSample& v) { return v.psi_rad / kDeg_rad; }},
        {"vx_kph", [](const VehicleSample& v) { return v.u_mps / kKph_mps; }},
        {"vy_kph", [](const VehicleSample& v) { return v.v_mps / kKph_mps; }},
        {"yaw_rate_dps", [](const VehicleSample& v) { return v.r_radps / kDeg_rad; }},
        {"ax_g", [](const VehicleSample& v) { return v.ax_mps2 / kG_mps2; }},
        {"ay_g", [](const VehicleSample& v) { return v.ay_mps2 / kG_mps2; }},
        {"yaw_accel_dps2", [](const VehicleSample& v) { return v.yaw_accel_radps2 / kDeg_rad; }},
        {"front_axle_force_N", [](const VehicleSample& v) { return v.front_axle_force_N; }},
        {"rear_axle_force_N", [](const VehicleSample& v) { return v.rear_axle_force_N; }},
        {"front_axle_slip_bool",
         [](const VehicleSample& v) { return v.front_axle == AxleState::kSlip ? 1.0 : 0.0; }},
        {"rear_axle_slip_bool",
         [](const VehicleSample& v) { return v.rear_axle == AxleState::kSlip ? 1.0 : 0.0; }},
        {"roll_deg", [](const VehicleSample& v) { return v.roll_rad / kDeg_rad; }},
        {"pitch_deg", [](const VehicleSample& v) { return v.pitch_rad / kDeg_rad; }},
        {"heave_m", [](const VehicleSample& v) { return v.heave_m; }},
    };
    for (const bool target : {false, true}) {
      // Pairs, not structured bindings: clang 14 (the fuzz preset) cannot capture a binding.
      for (const auto& column : vehicle_columns) {
        const Vehicle value = column.second;
        out.push_back(
            {std::string(target ? "target_" : "bullet_") + column.first,
             [target, value](const Sample& s) { return value(target ? s.target : s.bullet); }});
      }
    }
    const std::pair<const char*, double (*)(const ContactSample&)> contact_columns[] = {
        {"contact_overlap_m", [](const ContactSample& c) { return c.overlap_m; }},
        {"contact_fn_N", [](const ContactSample& c) { return c.normal_force_N; }},
        {"contact_ft_N", [](const ContactSample& c) { return c.tangent_force_N; }},
        {"contact_s_m", [](const ContactSample& c) { return c.position_m; }},
        {"contact_state_enum",
         [](const ContactSample& c) { return static_cast<double>(static_cast<int>(c.state)); }},
        {"contact_height_m", [](const ContactSample& c) { return c.height_m; }},
        {"contact_trace_drop_m", [](const ContactSample& c) { return c.trace_drop_m; }},
        {"contact_max_crush_m", [](const ContactSample& c) { return c.max_crush_m; }},
    };
    for (const auto& column : contact_columns) {
      const auto value = column.second;
      out.push_back({column.first, [value](const Sample& s) { return value(s.contact); }});
    }
    return out;
  }();
  return columns;
}

std::string TimeseriesCsvHeader() {
  std::string header = TimeseriesTable().HeaderLine();
  header.pop_back();  // the newline
  return header;
}

void WriteTimeseriesCsv(const std::filesystem::path& path, const Trajectory& trajectory) {
  const CsvTable<Sample>& table = TimeseriesTable();
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# sideswipe time history, model " << trajectory.model << ", " << trajectory.sample_hz
        << " Hz, accelerations unfiltered (CG, body frame)\n"
        << "# axle *_slip_bool: 1 slipping, 0 gripping; contact_state_enum: 0 open, 1 sliding, "
           "2 stuck; contact forces on the target (fn into its side, ft along its +x)\n"
        << table.HeaderLine();
    // The cells straight into one reused buffer (WriteCsvNumber, the characters of Cell()),
    // handed to the stream in blocks: the time history is the largest table the rig writes, and
    // a block that stays in the cache costs no fresh pages.
    const std::vector<TimeseriesColumn>& columns = TimeseriesColumns();
    std::vector<char> block(kBlockBytes + columns.size() * (kCsvNumberMaxChars + 1) + 1);
    char* const begin = block.data();
    char* p = begin;
    // The approach (t < 0) first, then the run from first contact: one uniform time grid.
    for (const std::vector<Sample>* part : {&trajectory.approach, &trajectory.samples}) {
      for (const Sample& s : *part) {
        for (std::size_t i = 0; i < columns.size(); ++i) {
          if (i) *p++ = ',';
          p = WriteCsvNumber(p, columns[i].value(s), kCellDigits);
        }
        *p++ = '\n';
        if (static_cast<std::size_t>(p - begin) >= kBlockBytes) {
          out.write(begin, p - begin);
          p = begin;
        }
      }
    }
    out.write(begin, p - begin);
  });
}

/// Where the approach started (null without one): its first time and each car's pose and speed.
json ApproachJson(const Trajectory& trajectory) {
  if (trajectory.approach.empty()) return nullptr;
  const Sample& first = trajectory.approach.front();
  auto car = [](const VehicleSample& v) {
    return json{{"x_m", v.x_m},
                {"y_m", v.y_m},
                {"heading_deg", v.psi_rad / kDeg_rad},
                {"speed_kph", std::hypot(v.u_mps, v.v_mps) / kKph_mps}};
  };
  return {{"start_s", first.t_s}, {"bullet", car(first.bullet)}, {"target", car(first.target)}};
}

namespace {

/// Where the energy went (docs/model.md "The energy budget"); null for a run without a budget.
json EnergyJson(const Trajectory& trajectory) {
  if (!trajectory.energy) return nullptr;
  const EnergyBudget& e = *trajectory.energy;
  return {{"kinetic_before_J", e.kinetic_before_J},
          {"kinetic_after_J", e.kinetic_after_J},
          {"contact_J", e.contact_J},
          {"tires_J", e.tires_J},
          {"other_J", e.other_J},
          {"stored_J", e.stored_J},
          {"residual_J", e.Residual_J()},
          {"closed_by_remainder", e.closed_by_remainder}};
}

/// Every contact episode in time order (docs/model.md "Contact episodes").
json ContactsJson(const Trajectory& trajectory) {
  json list = json::array();
  for (const ContactEpisode& ep : trajectory.contacts) {
    list.push_back({{"start_s", ep.start_s},
                    {"end_s", ep.end_s},
                    {"ended", ep.ended},
                    {"applied", ep.applied},
                    {"corner", ep.corner},
                    {"side", ep.side},
                    {"damage_length_m", ep.damage_length_m},
                    {"closing_speed_kph", ep.closing_speed_mps / kKph_mps},
                    {"impulse_Ns", std::hypot(ep.impulse_Ns[0], ep.impulse_Ns[1])}});
  }
  return list;
}

json ChecksJson(const std::vector<PhysicsCheck>& checks) {
  json list = json::array();
  for (const PhysicsCheck& c : checks) {
    list.push_back({{"name", c.name},
                    {"value", c.value},
                    {"bound", c.bound},
                    {"unit", c.unit},
                    {"passed", c.passed},
                    {"what", c.what}});
  }
  return list;
}

}  // namespace

std::string ResolvedScenarioJson(const Scenario& scenario) {
  return ScenarioJson(scenario).dump(2);
}

std::string SummaryJson(const Summary& summary, const Scenario& scenario,
                        const Trajectory& trajectory, const std::string& version) {
  const ContactSummary& c = summary.contact;
  json events = json::array();
  for (const Event& e : trajectory.events) events.push_back({{"t_s", e.t_s}, {"what", e.what}});
  const MeasuredValues& m = scenario.measured;
  json doc = {
      {"id", scenario.id},
      {"model", trajectory.model},
      {"target", VehicleSummaryJson(summary.target)},
      {"bullet", VehicleSummaryJson(summary.bullet)},
      {"contact",
       {{"reached_common_velocity", c.reached_common_velocity},
        {"time_to_common_velocity_s", Number(c.time_to_common_velocity_s)},
        {"separated", c.separated},
        {"separation_reason", trajectory.key.separation_reason},
        {"duration_s", Number(c.duration_s)},
        {"delta_t_s", Number(c.delta_t_s)},
        {"end_normal_force_N", Number(c.end_normal_force_N)},
        {"sliding_distance_m", Number(c.sliding_distance_m)},
        {"damage_length_m", Number(c.damage_length_m)},
        {"patch_width_m", Number(c.patch_width_m)},
        {"patch_width_source", m.patch_width_m ? "measured" : "default 0.15 m"},
        {"peak_normal_force_N", Number(c.peak_normal_force_N)},
        {"peak_overlap_m", Number(c.peak_overlap_m)},
        {"max_crush_m", Number(c.max_crush_m)},
        {"trace_drop_m", Number(c.trace_drop_m)}}},
      {"measured",
       {{"target_peak_ax_g", Optional(m.peak_ax_g)},
        {"target_peak_ay_g", Optional(m.peak_ay_g)},
        {"target_delta_v_kph", Optional(m.delta_v_mps, kKph_mps)},
        {"duration_s", Optional(m.duration_s)},
        {"damage_length_m", Optional(m.damage_length_m)},
        {"sliding_distance_m", Optional(m.SlidingDistance_m())}}},
      {"max_yaw_change_deg",
       Number(std::max(summary.bullet.max_yaw_change_rad, summary.target.max_yaw_change_rad) /
              kDeg_rad)},
      {"approach", ApproachJson(trajectory)},
      {"contacts", ContactsJson(trajectory)},
      {"energy", EnergyJson(trajectory)},
      {"checks", ChecksJson(summary.checks)},
      {"end_time_s", Number(summary.end_time_s)},
      {"end_reason", summary.end_reason},
      {"steps", trajectory.key.steps},
      {"events", events},
      {"provenance",
       {{"version", version}, {"model", trajectory.model}, {"scene", ScenarioJson(scenario)}}}};
  if (!trajectory.has_pulse) {
    // No contact pulse (the impulse model): what only a pulse gives is null, not a zero.
    for (const char* vehicle : {"target", "bullet"}) {
      for (const char* key :
           {"peak_ax_g", "peak_ay_g", "peak_ay_opposite_g", "peak_ax_raw_g", "peak_ay_raw_g"}) {
        doc[vehicle][key] = nullptr;
      }
    }
    for (const char* key :
         {"reached_common_velocity", "time_to_common_velocity_s", "duration_s", "delta_t_s",
          "sliding_distance_m", "damage_length_m", "peak_normal_force_N", "peak_overlap_m"}) {
      doc["contact"][key] = nullptr;
    }
  }
  return doc.dump(2) + "\n";
}

void WriteSummaryJson(const std::filesystem::path& path, const Summary& summary,
                      const Scenario& scenario, const Trajectory& trajectory,
                      const std::string& version) {
  WriteFileAtomically(path, SummaryJson(summary, scenario, trajectory, version));
}

}  // namespace sideswipe::core
