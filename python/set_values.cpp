// Python values as --set texts (see set_values.h).
#include "python/set_values.h"

#include <charconv>
#include <cmath>

#include "core/errors.h"
#include "core/quoted_string.h"

namespace sideswipe::python {
namespace py = pybind11;
namespace {

/// `value` as the shortest decimal text that reads back to the same double, in TOML's spelling.
std::string FloatText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, value);
  std::string out(text, r.ptr);
  // TOML needs a fraction or an exponent to read a float as one.
  if (out.find_first_of(".en") == std::string::npos) out += ".0";
  return out;
}

std::string ValueText(const std::string& key, const py::handle& value) {
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return FloatText(value.cast<double>());
  if (py::isinstance<py::str>(value)) return core::QuotedString(value.cast<std::string>());
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    for (const py::handle item : value) {
      out += (out.size() > 1 ? ", " : "") + ValueText(key, item);
    }
    return out + "]";
  }
  throw core::InputError("set: " + key,
                         "a " + py::str(py::type::of(value).attr("__name__")).cast<std::string>(),
                         "a number, bool, string or list of these, as --set takes them");
}

}  // namespace

std::vector<std::string> SetTexts(const py::dict& sets) {
  std::vector<std::string> texts;
  for (const auto& item : sets) {
    const std::string key = py::str(item.first).cast<std::string>();
    texts.push_back(key + "=" + ValueText(key, item.second));
  }
  return texts;
}

}  // namespace sideswipe::python
