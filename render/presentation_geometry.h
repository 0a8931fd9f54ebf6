// Triangles of the presentation view (no GL; docs/rendering.md "The presentation view"): a sky
// graded to the horizon, grass, a three-lane road along the target's initial heading with dashed
// lane lines and solid edge lines, a scale bar of 1 m blocks on the road with its labels, a shadow
// under each vehicle, both vehicles as shaded bodies (vehicle_mesh.h), the damage trace so far as
// a scrape on the target's struck side, and while in contact the contact point with a stalk up to
// the contact-force arrow, drawn above the roofs so no body hides it, its length proportional to
// the force. Every face is lit by lit_mesh.h's sun; lamps, markings and the arrow are unlit.
#pragma once

#include "render/camera.h"
#include "render/frame_snapshot.h"
#include "render/lit_mesh.h"
#include "render/triangle_batch.h"
#include "render/vehicle_mesh.h"

namespace sideswipe::render {

/// The insets of the presentation view (presentation_insets.h): small second views in the panel's
/// top-left corner for what the follow camera cannot show.
struct InsetStyle {
  bool damage = true;            ///< The target's struck side square on, the bullet not drawn.
  bool roll = true;              ///< Both vehicles from behind, when the run records roll.
  double width_fraction = 0.34;  ///< Inset width over the panel width [-].
  double aspect = 2.4;           ///< Inset width over its height [-].
  Rgb8 frame{236, 236, 230};     ///< Border round each inset.
};

struct PresentationStyle {
  Lighting lighting;
  InsetStyle insets;
  VehicleLook look;
  Rgb8 sky_horizon{196, 210, 224};
  Rgb8 sky_zenith{104, 142, 190};
  Rgb8 grass{96, 116, 80};
  Rgb8 asphalt{88, 90, 94};
  Rgb8 lane_paint{232, 232, 226};
  Rgb8 scale_dark{24, 24, 26};
  Rgb8 scale_light{240, 240, 236};
  Rgb8 trace{250, 206, 30};  ///< Scrape on the target's side: yellow, apart from paint and trim.
  Rgb8 arrow{255, 140, 20};
  Rgb8 contact_point{255, 255, 255};
  double scale_bar_m = 5.0;  ///< Length of the scale bar, in 1 m blocks [m].
  /// Contact force per metre of arrow [N/m]: O3's peak of about 5 kN gives a 2 m arrow.
  double arrow_N_per_m = 2500.0;
  double arrow_max_length_m = 3.0;  ///< Longest arrow drawn [m].
  /// Contact height when the run gives none (planar models): a bumper's height [m].
  double default_contact_height_m = 0.5;
  double trace_half_height_m = 0.1;  ///< Half height of the scrape [m].
};

/// The camera's eye in inertial coordinates [m].
Eigen::Vector3d EyeOf(const Camera& camera);

/// The pieces of the view, for the insets (presentation_insets.h) as well: the sky, grass, road,
/// lanes and scale bar round `camera`'s eye; a vehicle's shadow; the damage trace so far on the
/// target's struck side; the contact point, stalk and force arrow (while in contact).
void AddPresentationGround(const FrameSnapshot& frame, const Camera& camera,
                           const PresentationStyle& style, TriangleBatch& out);
void AddVehicleShadow(const VehicleSnapshot& v, const PresentationStyle& style, TriangleBatch& out);
void AddDamageTrace(const FrameSnapshot& frame, const PresentationStyle& style, LitMesh& mesh);
void AddContactForce(const FrameSnapshot& frame, const PresentationStyle& style, LitMesh& mesh);

/// All triangles of `frame` in the presentation view seen by `camera` (for the sky and the
/// ground's extent), in inertial metres.
void BuildPresentationGeometry(const FrameSnapshot& frame, const Camera& camera,
                               const PresentationStyle& style, TriangleBatch& out);

}  // namespace sideswipe::render
