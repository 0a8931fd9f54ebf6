// The animation section (see animation_section.h).
#include "report/animation_section.h"

#include "core/text_format.h"

namespace sideswipe::report {

void AppendAnimationSection(const ReportInput& input, std::string& markdown) {
  const AnimationSettings& a = kAnimation;
  markdown += std::string("## Animation of ") + a.test_id + "\n\n";
  if (!input.animation) {
    markdown += std::string(a.test_id) + " did not run, so there is no animation.\n\n";
    return;
  }
  const studies::CrushRun* crush = input.studies().Crush(a.test_id);
  if (crush && !crush->run && !crush->refused) {
    markdown +=
        std::string("(The crush model failed on ") + a.test_id + ": " + crush->error + ".)\n\n";
  }
  const RenderedAnimation& r = *input.animation;
  if (!r.presentation_error.empty()) {
    markdown += "The presentation video could not be rendered: " + r.presentation_error + "\n\n";
  } else if (r.presentation_frames > 0) {
    markdown += core::Format(
        "Presentation view of the first %.1f s of %s (spring model), %d frames at %.0f frames/s, "
        "%dx%d: the vehicles drawn from their dimensions on a road with 3.5 m lanes and a 5 m "
        "scale bar, the camera following the contact; the orange arrow is the contact force on "
        "the target, the yellow band the damage trace so far, and the inset at the top left shows "
        "the target's struck side with the bullet left out, where the scrape is. Click the poster "
        "for the video.\n\n",
        a.presentation_end_s, a.test_id, r.presentation_frames, a.presentation_fps,
        a.presentation_width_px, a.presentation_height_px);
    markdown += std::string("[![") + a.test_id + " presentation view at peak contact force](" +
                a.presentation_poster_file + ")](" + a.presentation_file + ")\n\n";
  }
  if (!r.error.empty()) {
    markdown += "The animation could not be rendered: " + r.error + "\n\n";
    return;
  }
  markdown += core::Format(
      "For digitising: overhead view of the first %.1f s of %s (%s), %d frames at %.0f frames/s, "
      "rendered offscreen by `sideswipe render`: bullet blue, target red, each with its two roof "
      "markers (the digitising targets); the white dot is the contact point on the target's "
      "undeformed side, the dark band the damage trace so far, the orange arrow the contact force "
      "on the target (1 m per 5 kN), grid 1 m.\n\n",
      a.end_s, a.test_id, r.with_crush ? "spring model left, crush model right" : "spring model",
      r.frames, a.fps);
  markdown += std::string("![") + a.test_id + " animation](" + a.file + ")\n\n";
  markdown += core::Format("Poster at the peak contact force (t = %.3f s):\n\n", r.poster_t_s);
  markdown += std::string("![") + a.test_id + " at peak contact force](" + a.poster_file + ")\n\n";
}

}  // namespace sideswipe::report
