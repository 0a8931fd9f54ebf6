// Study provenance file (see study_provenance.h).
#include "cli/study_provenance.h"

#include "cli/scene_run.h"
#include "core/atomic_file.h"
#include "core/quoted_string.h"
#include "core/trajectory_io.h"

namespace sideswipe::cli {

std::string JsonString(const std::string& text) { return core::QuotedString(text); }

void WriteStudyProvenance(const std::filesystem::path& dir, const std::string& command,
                          const core::Scenario& scenario,
                          const std::vector<std::pair<std::string, std::string>>& settings) {
  std::string json = "{\n  \"command\": " + JsonString(command) +
                     ",\n  \"version\": " + JsonString(Version()) + ",\n  \"settings\": {";
  for (std::size_t i = 0; i < settings.size(); ++i) {
    json += (i ? ",\n    " : "\n    ") + JsonString(settings[i].first) + ": " + settings[i].second;
  }
  json += settings.empty() ? "},\n" : "\n  },\n";
  json += "  \"scene\": " + core::ResolvedScenarioJson(scenario) + "\n}\n";
  core::WriteFileAtomically(dir / "provenance.json", json);
}

}  // namespace sideswipe::cli
