// Triangles of one panel's 3-D scene (no GL): the ground (left out of the overhead view, where it
// fills the panel and the drawer clears the panel to its colour instead) with a 1 m grid drawn as
// thin quads (GL lines vanish under multisampling on llvmpipe), each vehicle as a lower body and a
// cabin at its real length, width and height with its wheels, its two roof markers (the digitising
// targets, drawn highest so nothing covers them from above), the contact point, the damage trace on
// the target's struck side, the crush profile when there is one and the contact-force arrow ending
// at the contact point. The overhead view draws the wheels as a plan (dark plates on the body),
// since a body hides its wheels from straight above.
#pragma once

#include "render/camera.h"
#include "render/frame_snapshot.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {

struct SceneStyle {
  Rgb8 ground{98, 104, 98};           ///< Asphalt grey-green.
  Rgb8 grid{146, 152, 146};           ///< Grid lines.
  double grid_spacing_m = 1.0;        ///< Grid line spacing [m].
  double grid_line_width_m = 0.02;    ///< Grid line width in the perspective view [m].
  double grid_line_width_px = 1.5;    ///< Grid line width in the overhead view [px].
  double grid_half_extent_m = 14.0;   ///< Grid drawn this far around the view centre [m].
  Rgb8 glass{72, 86, 100};            ///< Cabin sides (windows).
  Rgb8 wheel{24, 24, 24};             ///< Tires.
  Rgb8 lamp{240, 232, 190};           ///< Head lamps (show the front).
  Rgb8 trace{60, 12, 12};             ///< Damage trace on the target's side.
  Rgb8 crush{240, 120, 30};           ///< Crush profile.
  Rgb8 arrow{250, 140, 20};           ///< Contact-force arrow.
  Rgb8 contact_point{255, 255, 255};  ///< Contact point dot.
  /// Contact force per metre of arrow [N/m]; O3's peak of about 5 kN gives a 1 m arrow.
  double arrow_N_per_m = 5000.0;
  double arrow_max_length_m = 2.0;  ///< Longest arrow drawn [m].
};

/// All triangles of `frame` seen by `camera`, in inertial metres.
void BuildSceneGeometry(const FrameSnapshot& frame, const Camera& camera, const SceneStyle& style,
                        TriangleBatch& out);

}  // namespace sideswipe::render
