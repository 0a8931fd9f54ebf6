// The report's animation section: a short GIF of O3 (the spring model beside the crush model when
// that model is available) and its poster PNG at the moment of peak contact force, rendered into
// the report's output folder and linked from REPORT.md. Kept small (640x360, 15 frames/s, the first
// 2 s) so the committed media stay well under 5 MB.
#pragma once

#include <string>

#include "cli/reproduce_report.h"

namespace sideswipe::cli {

/// Renders OUT/O3_animation.gif and OUT/O3_animation.png and appends the section linking them; a
/// render failure (no ffmpeg, no OSMesa) becomes a note in the section, not a failed report.
void AppendAnimationSection(const ReproduceResults& results, std::string& markdown);

}  // namespace sideswipe::cli
