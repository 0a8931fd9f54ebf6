// Insets of the presentation view (docs/rendering.md "Insets"): small second views in the top-left
// corner of a presentation panel for what the follow camera cannot show. In a sideswipe the
// striking car covers the very part of the target it has just scraped, so the damage inset looks
// square at the target's struck side with the bullet not drawn, a 1 m ruler on the ground along
// the side and the scrape's length so far in its title. A run that records body roll adds a view
// from behind both vehicles along the road at eye height, where a roll of a few degrees reads
// against the horizontal ground. Both are telephoto views (14 degrees) that follow the target, so
// their scale barely changes across the body. No GL: the drawer draws the triangles built here.
#pragma once

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame_renderer.h"
#include "render/presentation_geometry.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {

enum class InsetKind { kDamage, kRoll };

struct Inset {
  InsetKind kind = InsetKind::kDamage;
  PanelRect rect;  ///< Place in the panel, from the panel's top-left corner [px].
  Camera camera;   ///< Its size is the rect's.
  int border_px = 2;
};

/// The insets of a `width_px` x `height_px` presentation panel showing `frame`, top to bottom
/// (none when the panel is too small for them to be legible).
std::vector<Inset> PresentationInsets(const FrameSnapshot& frame, int width_px, int height_px,
                                      const InsetStyle& style);

/// Scene triangles of `inset` (inertial metres, seen by inset.camera).
void BuildInsetGeometry(const FrameSnapshot& frame, const Inset& inset,
                        const PresentationStyle& style, TriangleBatch& out);

/// The inset's title line, e.g. "TARGET LEFT SIDE, BULLET NOT DRAWN   SCRAPE 1.42 M".
std::string InsetTitle(const FrameSnapshot& frame, InsetKind kind);

/// Length of the damage trace so far along the target's side [m] (0 without one).
double DamageTraceLength_m(const FrameSnapshot& frame);

/// The title band of `inset` in its own pixel coordinates (column right, row down).
void BuildInsetLabel(const FrameSnapshot& frame, const Inset& inset, TriangleBatch& out);

}  // namespace sideswipe::render
