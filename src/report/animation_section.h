// The report's animation section: a presentation-view MP4 of one test (shaded vehicles on a road,
// the camera following the contact) with its poster, and a short overhead GIF for digitising (the
// spring model beside the crush model when that model ran on it) with its poster PNG at the moment
// of peak contact force. Drawing is not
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
  // The presentation view of the spring model's run (docs/rendering.md): its first 3 s (the
  // contact and the separation) as an MP4 at 1280x720 and 30 frames/s, its poster at the peak
  // contact force shown in the report.
  double presentation_end_s = 3.0;  ///< Last drawn time [s].
  int presentation_width_px = 1280;
  int presentation_height_px = 720;
  double presentation_fps = 30.0;
  const char* presentation_file = "O3_presentation.mp4";
  const char* presentation_poster_file = "O3_presentation.png";
};

/// The report's animation settings.
inline constexpr AnimationSettings kAnimation{};

/// Appends the section linking OUT/O3_animation.gif and its poster, or what stopped it.
void AppendAnimationSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
