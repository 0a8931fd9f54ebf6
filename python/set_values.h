// The `set` argument of sideswipe.load_scene (docs/python.md "Scenes"): a dict of scene keys to
// Python values, turned into the "section.key=value" texts the CLI's --set takes, so the one
// loader (core/scenario_loader.h) reads them and reports its errors in the CLI's words.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace sideswipe::python {

/// Each item of `sets` as "key=value": int and float as TOML numbers (floats with every digit,
/// inf and nan as TOML writes them), bool as true/false, str as a quoted TOML string, list and
/// tuple as a TOML array of these. Throws core::InputError naming the key and the value's type for
/// anything else.
std::vector<std::string> SetTexts(const pybind11::dict& sets);

}  // namespace sideswipe::python
