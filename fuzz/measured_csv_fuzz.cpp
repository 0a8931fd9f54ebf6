// libFuzzer target for the measured-data CSV reader (issue "Hardening"): any bytes must parse or
// give an InputError, never crash, leak or hit undefined behaviour; a parsed series is checked for
// the invariants its consumers rely on.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/errors.h"
#include "core/measured_series.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sideswipe::core::MeasuredSeries m = sideswipe::core::ParseMeasuredCsv(text, "fuzz.csv");
    for (std::size_t i = 1; i < m.t_s.size(); ++i) {
      if (!(m.t_s[i] > m.t_s[i - 1])) std::abort();  // times strictly increasing
    }
    for (const auto& channel : m.values) {
      if (!channel.empty() && channel.size() != m.t_s.size()) std::abort();  // one per sample
      for (double v : channel) {
        if (std::isinf(v)) std::abort();  // missing samples are NaN, never infinite
      }
    }
  } catch (const sideswipe::core::InputError&) {
  }
  return 0;
}
