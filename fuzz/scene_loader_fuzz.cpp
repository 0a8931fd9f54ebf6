// libFuzzer target for the scene and vehicle loaders (issue "Hardening"): any bytes given as a
// scene file (first byte even) or as the bullet's vehicle file (first byte odd) must load or give
// an InputError, never crash, leak or hit undefined behaviour. The shipped vehicle files are copied
// into a scratch tree so that a fuzzed scene can name them.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/scenario_loader.h"

namespace {

std::filesystem::path g_root;

void WriteFile(const std::filesystem::path& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_root = std::filesystem::temp_directory_path() /
           ("sideswipe-fuzz-" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(g_root / "tests");
  std::filesystem::create_directories(g_root / "vehicles");
  const std::filesystem::path data = std::filesystem::path(SIDESWIPE_SOURCE_DIR) / "data";
  for (const auto& entry : std::filesystem::directory_iterator(data / "vehicles")) {
    std::filesystem::copy_file(entry.path(), g_root / "vehicles" / entry.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
  std::filesystem::copy_file(data / "tests" / "O3.toml", g_root / "tests" / "base.toml",
                             std::filesystem::copy_options::overwrite_existing);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool as_vehicle = (data[0] & 1u) != 0;
  const char* text = reinterpret_cast<const char*>(data + 1);
  try {
    if (as_vehicle) {
      const std::filesystem::path path = g_root / "vehicles" / "fuzz_vehicle.toml";
      WriteFile(path, text, size - 1);
      sideswipe::core::LoadVehicle(path.string());
    } else {
      const std::filesystem::path path = g_root / "tests" / "fuzz_scene.toml";
      WriteFile(path, text, size - 1);
      sideswipe::core::LoadScenario(path.string());
    }
  } catch (const sideswipe::core::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
