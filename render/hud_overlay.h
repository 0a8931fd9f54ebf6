// The heads-up display of one panel, in that panel's pixels: a translucent dark box in the top-left
// corner with the title, the time, both vehicles' speeds and the target's a_x. The corner stays
// clear of the roof markers when the overhead camera frames the event with its usual margin.
#pragma once

#include <string>
#include <vector>

#include "render/frame_snapshot.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {

/// Text lines of the HUD, e.g. "T 0.716 S".
std::vector<std::string> HudLines(const HudValues& hud);

/// Triangles of the HUD for a panel `width_px` x `height_px` (pixel coordinates, row down);
/// the background box has `alpha` < 255.
void BuildHudGeometry(const HudValues& hud, int width_px, int height_px, TriangleBatch& out);

}  // namespace sideswipe::render
