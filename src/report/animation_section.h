// The report's animation section: a short GIF of one test (the spring model beside the crush model
// when that model ran on it) and its poster PNG at the moment of peak contact force. Drawing is not
// a study and not formatting: the CLI renders it from the results' runs after they exist
// (render/), with the settings below, and hands the outcome to the report as a RenderedAnimation.
// Kept small (640x360, 15 frames/s, the first 2 s) so the committed media stay well under 5 MB.
#pragma once

#include <string>

#include "report/report.h"

namespace sideswipe::report {

/// What the animation shows and how it is drawn.
struct AnimationSettings {
  const char* test_id = "O3";
  int width_px = 640;
  int height_px = 360;
  double fps = 15.0;
  double end_s = 2.0;                            ///< Last drawn time [s].
  const char* file = "O3_animation.gif";         ///< In the output folder.
  const char* poster_file = "O3_animation.png";  ///< Written beside it by the renderer.
};

/// The report's animation settings.
inline constexpr AnimationSettings kAnimation{};

/// Appends the section linking OUT/O3_animation.gif and its poster, or what stopped it.
void AppendAnimationSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
