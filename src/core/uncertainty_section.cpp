// The [uncertainty] section (see uncertainty_section.h).
#include "core/uncertainty_section.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/errors.h"
#include "core/scene_schema.h"
#include "core/section_keys.h"
#include "core/toml_file.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 11> kInputs{"contact.stiffness",
                                                   "impact.approach_angle",
                                                   "contact.mu_slide",
                                                   "tires.mu",
                                                   "bullet.mass",
                                                   "target.mass",
                                                   "bullet.yaw_inertia",
                                                   "target.yaw_inertia",
                                                   "impact.contact_point_x",
                                                   "impact.target_speed",
                                                   "measured.patch_width"};

// The numbers of a range (section_keys.h): plus_minus and sd as fractions of the width of the
// varied key's own range, the percentage and rho as they are written.
// clang-format off
const KeySpec kKeys[] = {
  {.section = "uncertainty", .base = "plus_minus", .range = Range::kClosed, .lo = 0.0, .hi = 1.0,
   .doc = "half range in the key's unit, at most the width of the key's range"},
  {.section = "uncertainty", .base = "plus_minus_percent", .range = Range::kUpperOpen, .lo = 0.0,
   .hi = 100.0, .doc = "half range as a percentage of the scene's value"},
  {.section = "uncertainty", .base = "sd", .range = Range::kLowerOpen, .lo = 0.0, .hi = 1.0,
   .doc = "standard deviation in the key's unit, at most the width of the key's range"},
  {.section = "uncertainty", .base = "rho", .range = Range::kClosed, .lo = -1.0, .hi = 1.0,
   .doc = "correlation of two inputs"},
};
// clang-format on
const KeySpec& Row(std::string_view base) {
  for (const KeySpec& row : kKeys) {
    if (row.base == base) return row;
  }
  throw std::logic_error("no [uncertainty] row " + std::string(base));
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string InputList() {
  std::string list;
  for (std::string_view path : kInputs) list += (list.empty() ? "" : ", ") + std::string(path);
  return list + " (each with the unit suffix of its --set key, e.g. \"impact.approach_angle_deg\")";
}

/// The schema row and SI factor of `key`; throws naming `where` for a path the studies cannot vary.
struct KeyInfo {
  std::string path;  ///< "section.base".
  const KeySpec* spec = nullptr;
  std::string suffix;
  double factor = 1.0;
};

KeyInfo Resolve(const std::string& key, const std::string& where) {
  const std::size_t dot = key.find('.');
  const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
  const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
  const KeyMatch match = MatchKey(section, name);
  KeyInfo info;
  if (match.spec != nullptr) info.path = section + "." + std::string(match.spec->base);
  if (match.spec == nullptr ||
      std::find(kInputs.begin(), kInputs.end(), info.path) == kInputs.end()) {
    throw InputError(where + ": uncertainty.\"" + key + "\"", "an input the studies cannot vary",
                     "one of " + InputList());
  }
  if (match.unknown_unit) {
    throw InputError(where + ": uncertainty.\"" + key + "\"", "unit '" + match.suffix + "'",
                     "a " + std::string(units::KindName(match.spec->kind)) + " unit (" +
                         units::UnitList(match.spec->kind) + ")");
  }
  info.spec = match.spec;
  info.suffix = match.suffix;
  info.factor = units::ToSiFactor(match.spec->kind, match.suffix).value_or(1.0);
  return info;
}

/// The largest value of a spread (`row`: plus_minus or sd) of input `info` [SI]: the row's upper
/// bound times the width of the input's own range.
double MaxSpread(const KeyInfo& info, std::string_view row) {
  return Row(row).hi * (info.spec->hi - info.spec->lo);
}

/// Whether spread `a` (in the key's unit) is finite and within `row`'s bounds for `info`.
bool SpreadInRange(const KeyInfo& info, std::string_view row, double a) {
  const KeySpec& spec = Row(row);
  const double si = a * info.factor;
  const double max = MaxSpread(info, row);
  if (!std::isfinite(a) || !std::isfinite(si)) return false;
  return (spec.range == Range::kLowerOpen ? si > 0.0 : si >= 0.0) && si <= max;
}

/// "in [0, W] unit" for spread `row` of `info`, W in the key's unit.
std::string SpreadRange(const KeyInfo& info, std::string_view row) {
  std::ostringstream max;
  max.precision(6);  // as the ranges of ExpectedRange
  max << MaxSpread(info, row) / info.factor;
  const std::string open = Row(row).range == Range::kLowerOpen ? "(" : "[";
  return "in " + open + "0, " + max.str() + "]" + (info.suffix.empty() ? "" : " " + info.suffix) +
         " (the width of the key's range)";
}

UncertainRange Checked(const KeyInfo& info, const std::string& key, UncertainRange::Form form,
                       double a, double b, const std::string& where, const std::string& written) {
  const std::string at = where + ": uncertainty.\"" + key + "\"";
  UncertainRange r;
  r.form = form;
  r.origin = where;
  r.written = "\"" + key + "\" = " + written;
  switch (form) {
    case UncertainRange::Form::kInterval:
      r.lo = a * info.factor;
      r.hi = b * info.factor;
      if (!std::isfinite(a) || !std::isfinite(b) || !(a <= b) || !InSpecRange(*info.spec, r.lo) ||
          !InSpecRange(*info.spec, r.hi)) {
        std::string each = ExpectedRange(*info.spec, info.suffix);  // "a ..." or "an ..."
        each = each.substr(each.find(' ') + 1);
        throw InputError(at, written, "[lo, hi] with lo <= hi, each " + each);
      }
      break;
    case UncertainRange::Form::kPlusMinus:
      r.lo = -(a * info.factor);
      r.hi = a * info.factor;
      if (!SpreadInRange(info, "plus_minus", a) || a != b) {
        throw InputError(at, written,
                         "{ plus_minus = h } with h " + SpreadRange(info, "plus_minus"));
      }
      break;
    case UncertainRange::Form::kFraction:
      r.lo = 1.0 - a;
      r.hi = 1.0 + a;
      if (!InSpecRange(Row("plus_minus_percent"), 100.0 * a) || a != b) {
        throw InputError(at, written, "{ plus_minus_percent = p } with 0 <= p < 100");
      }
      break;
  }
  return r;
}

/// A range written as a table: { plus_minus = h }, { plus_minus_percent = p }, or either of those
/// or bounds = [lo, hi] with distribution = "uniform" | "normal" (normal: sd = s and, with
/// bounds only, mean = m; all in the key's unit).
UncertainRange ReadForm(const toml::table& form, const KeyInfo& info, const std::string& key,
                        const std::string& path, const std::string& written) {
  const std::string at = path + ": uncertainty.\"" + key + "\"";
  const std::optional<double> pm = form["plus_minus"].value<double>();
  const std::optional<double> pct = form["plus_minus_percent"].value<double>();
  const toml::array* bounds = form["bounds"].as_array();
  const std::optional<std::string> distribution = form["distribution"].value<std::string>();
  const std::optional<double> mean = form["mean"].value<double>();
  const std::optional<double> sd = form["sd"].value<double>();
  const int range_keys = (pm ? 1 : 0) + (pct ? 1 : 0) + (bounds ? 1 : 0);
  const std::size_t known =
      static_cast<std::size_t>(range_keys) + (distribution ? 1 : 0) + (mean ? 1 : 0) + (sd ? 1 : 0);
  const std::string expected =
      "{ plus_minus = h }, { plus_minus_percent = p }, or { distribution = \"uniform\" | "
      "\"normal\", one of bounds = [lo, hi], plus_minus = h, plus_minus_percent = p; normal "
      "also sd = s > 0 and, with bounds, optionally mean = m inside them }";
  if (range_keys != 1 || known != form.size() || (bounds && !distribution)) {
    throw InputError(at, written, expected);
  }
  if (form.contains("distribution") && !distribution) throw InputError(at, written, expected);
  if (distribution && *distribution != "uniform" && *distribution != "normal") {
    throw InputError(at, "distribution \"" + *distribution + "\"", "\"uniform\" or \"normal\"");
  }
  const bool normal = distribution && *distribution == "normal";
  if (normal != sd.has_value() || (mean && (!normal || !bounds))) {
    throw InputError(at, written, expected);
  }
  UncertainRange range;
  if (bounds) {
    const std::optional<double> lo =
        bounds->size() == 2 ? (*bounds)[0].value<double>() : std::nullopt;
    const std::optional<double> hi =
        bounds->size() == 2 ? (*bounds)[1].value<double>() : std::nullopt;
    if (!lo || !hi) throw InputError(at, written, "bounds = [lo, hi], two numbers");
    range = Checked(info, key, UncertainRange::Form::kInterval, *lo, *hi, path, written);
  } else if (pm) {
    range = Checked(info, key, UncertainRange::Form::kPlusMinus, *pm, *pm, path, written);
  } else {
    range = Checked(info, key, UncertainRange::Form::kFraction, *pct / 100.0, *pct / 100.0, path,
                    written);
  }
  if (normal) {
    if (!SpreadInRange(info, "sd", *sd)) {
      throw InputError(at, "sd = " + Number(*sd),
                       "a standard deviation " + SpreadRange(info, "sd"));
    }
    range.distribution = UncertainRange::Distribution::kNormal;
    range.sd = *sd * info.factor;
    if (mean) {
      range.mean = *mean * info.factor;
      if (!(range.mean >= range.lo && range.mean <= range.hi)) {
        throw InputError(at, "mean = " + Number(*mean), "a mean inside the bounds");
      }
    }
  }
  return range;
}

/// The input path a correlation names: a path of UncertainInputPaths, or a key with unit suffix.
std::string CorrelatedInput(const std::string& name, const std::string& at) {
  if (std::find(kInputs.begin(), kInputs.end(), name) != kInputs.end()) return name;
  try {
    return Resolve(name, at).path;
  } catch (const InputError&) {
    throw InputError(at, "\"" + name + "\"", "an input the studies can vary: " + InputList());
  }
}

/// correlations = [["a", "b", rho], ...]: appends to `out` (a pair given again replaces).
void ReadCorrelations(const toml::node& node, const std::string& path, UncertaintyParams& out) {
  const std::string at = path + ": uncertainty.correlations";
  const std::string expected =
      "[[\"input a\", \"input b\", rho], ...] with two different inputs and -1 <= rho <= 1";
  const toml::array* list = node.as_array();
  if (list == nullptr) throw InputError(at, "not an array", expected);
  for (const toml::node& entry : *list) {
    std::ostringstream text;
    entry.visit([&text](auto&& n) { text << n; });
    const toml::array* triple = entry.as_array();
    const std::optional<std::string> a =
        triple && triple->size() == 3 ? (*triple)[0].value<std::string>() : std::nullopt;
    const std::optional<std::string> b =
        triple && triple->size() == 3 ? (*triple)[1].value<std::string>() : std::nullopt;
    const std::optional<double> rho =
        triple && triple->size() == 3 ? (*triple)[2].value<double>() : std::nullopt;
    if (!a || !b || !rho) throw InputError(at, text.str(), expected);
    const double r = rho.value_or(0.0);
    if (!InSpecRange(Row("rho"), r)) {
      throw InputError(at, text.str(), "a correlation rho in [-1, 1]");
    }
    UncertainCorrelation c;
    c.a = CorrelatedInput(*a, at);
    c.b = CorrelatedInput(*b, at);
    c.rho = r;
    c.written = path + ": " + text.str();
    if (c.a == c.b) throw InputError(at, text.str(), expected);
    std::erase_if(out.correlations, [&c](const UncertainCorrelation& old) {
      return (old.a == c.a && old.b == c.b) || (old.a == c.b && old.b == c.a);
    });
    out.correlations.push_back(std::move(c));
  }
}

/// Every correlation joins two inputs that have a range, and the matrix (1 on the diagonal) is
/// positive definite (a Cholesky factorisation succeeds with pivots above 1e-12).
void CheckCorrelations(const UncertaintyParams& params, const std::string& path) {
  const std::string at = path + ": uncertainty.correlations";
  std::vector<std::string> names;
  for (const UncertainCorrelation& c : params.correlations) {
    for (const std::string& input : {c.a, c.b}) {
      if (!params.inputs.contains(input)) {
        throw InputError(at, c.written,
                         "inputs that have a range in [uncertainty] (" + input + " has none)");
      }
      if (std::find(names.begin(), names.end(), input) == names.end()) names.push_back(input);
    }
  }
  const std::size_t n = names.size();
  if (n == 0) return;
  auto index = [&names](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  std::vector<double> m(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) m[i * n + i] = 1.0;
  for (const UncertainCorrelation& c : params.correlations) {
    m[index(c.a) * n + index(c.b)] = m[index(c.b) * n + index(c.a)] = c.rho;
  }
  for (std::size_t j = 0; j < n; ++j) {
    double pivot = m[j * n + j];
    for (std::size_t k = 0; k < j; ++k) pivot -= m[j * n + k] * m[j * n + k];
    if (!(pivot > 1e-12)) {
      std::string all;
      for (const UncertainCorrelation& c : params.correlations) {
        all += (all.empty() ? "" : ", ") + c.written;
      }
      throw InputError(at, all,
                       "a positive definite correlation matrix (no rho of +/-1, no "
                       "contradicting triples)");
    }
    m[j * n + j] = std::sqrt(pivot);
    for (std::size_t i = j + 1; i < n; ++i) {
      double x = m[i * n + j];
      for (std::size_t k = 0; k < j; ++k) x -= m[i * n + k] * m[j * n + k];
      m[i * n + j] = x / m[j * n + j];
    }
  }
}

/// Reads the [uncertainty] keys of `root` (file `path`) into `out`; `defaults` marks them so.
void ReadTable(const toml::table& table, const std::string& path, bool defaults,
               UncertaintyParams& out, std::string* defaults_file) {
  for (const auto& [key_node, node] : table) {
    const std::string key(key_node.str());
    if (key == "defaults") {
      const auto* file = node.as_string();
      if (defaults_file == nullptr || file == nullptr) {
        throw InputError(path + ": uncertainty.defaults",
                         defaults ? "a nested defaults file" : "not a string",
                         defaults ? "no defaults key in a defaults file"
                                  : "the defaults file, relative to the scene, e.g. "
                                    "\"../uncertainty/defaults.toml\"");
      }
      *defaults_file = file->get();
      continue;
    }
    if (key == "correlations") {
      ReadCorrelations(node, path, out);
      continue;
    }
    const KeyInfo info = Resolve(key, path);
    std::ostringstream text;
    node.visit([&text](auto&& n) { text << n; });
    const std::string written = text.str();
    UncertainRange range;
    if (const toml::array* array = node.as_array()) {
      const std::optional<double> lo =
          array->size() == 2 ? (*array)[0].value<double>() : std::nullopt;
      const std::optional<double> hi =
          array->size() == 2 ? (*array)[1].value<double>() : std::nullopt;
      if (!lo || !hi) {
        throw InputError(path + ": uncertainty.\"" + key + "\"", written,
                         "[lo, hi], two numbers in the key's unit");
      }
      range = Checked(info, key, UncertainRange::Form::kInterval, *lo, *hi, path, written);
    } else if (const toml::table* form = node.as_table()) {
      range = ReadForm(*form, info, key, path, written);
    } else {
      throw InputError(path + ": uncertainty.\"" + key + "\"", written,
                       "[lo, hi], { plus_minus = h } or { plus_minus_percent = p }");
    }
    range.from_defaults = defaults;
    out.inputs[info.path] = range;
  }
}

const toml::table* UncertaintyTable(const toml::table& root, const std::string& path) {
  const toml::node* node = root.get("uncertainty");
  if (node == nullptr) return nullptr;
  if (const toml::table* table = node->as_table()) return table;
  throw InputError(path + ": uncertainty", "not a table", "an [uncertainty] section");
}

}  // namespace

std::span<const std::string_view> UncertainInputPaths() { return kInputs; }

std::span<const KeySpec> UncertaintyKeys() { return kKeys; }

UncertaintyParams LoadUncertainty(const std::string& scene_path) {
  UncertaintyParams params;
  const toml::table root = ParseTomlFile(scene_path);
  const toml::table* table = UncertaintyTable(root, scene_path);
  if (table == nullptr) return params;
  UncertaintyParams own;
  ReadTable(*table, scene_path, false, own, &params.defaults_file);
  if (!params.defaults_file.empty()) {
    const fs::path file =
        (fs::path(scene_path).parent_path() / params.defaults_file).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      throw InputError(scene_path + ": uncertainty.defaults", "\"" + params.defaults_file + "\"",
                       "an existing defaults file (" + file.string() + " not found)");
    }
    const toml::table defaults_root = ParseTomlFile(file.string());
    const toml::table* defaults = UncertaintyTable(defaults_root, file.string());
    if (defaults == nullptr) {
      throw InputError(file.string() + ": [uncertainty]", "nothing",
                       "an [uncertainty] section with the default ranges");
    }
    ReadTable(*defaults, file.string(), true, params, nullptr);
  }
  for (auto& [path, range] : own.inputs) params.inputs[path] = range;
  for (UncertainCorrelation& c : own.correlations) {
    std::erase_if(params.correlations, [&c](const UncertainCorrelation& old) {
      return (old.a == c.a && old.b == c.b) || (old.a == c.b && old.b == c.a);
    });
    params.correlations.push_back(std::move(c));
  }
  CheckCorrelations(params, scene_path);
  return params;
}

std::pair<std::string, UncertainRange> MakeUncertainRange(const std::string& key,
                                                          UncertainRange::Form form, double a,
                                                          double b, const std::string& where) {
  const KeyInfo info = Resolve(key, where);
  const std::string written = form == UncertainRange::Form::kInterval
                                  ? "[" + Number(a) + ", " + Number(b) + "]"
                              : form == UncertainRange::Form::kPlusMinus
                                  ? "{ plus_minus = " + Number(a) + " }"
                                  : "{ plus_minus_percent = " + Number(100.0 * a) + " }";
  return {info.path, Checked(info, key, form, a, b, where, written)};
}

}  // namespace sideswipe::core
