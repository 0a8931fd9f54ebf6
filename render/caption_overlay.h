// The presentation view's caption, in the panel's pixels: a translucent band along the bottom with
// the title and model, the time, both speeds in km/h, the contact force and both roll angles, and
// a key line (what the arrow, the scrape and the scale bar mean); and a name tag above each
// vehicle, placed where the camera sees its roof.
#pragma once

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame_snapshot.h"
#include "render/presentation_geometry.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {

/// The caption's lines: values first, then the key.
std::vector<std::string> CaptionLines(const FrameSnapshot& frame, const PresentationStyle& style);

/// Triangles of the caption and name tags for a `camera.width_px` x `camera.height_px` panel
/// (pixel coordinates, row down), with translucent backgrounds.
void BuildCaptionGeometry(const FrameSnapshot& frame, const Camera& camera,
                          const PresentationStyle& style, TriangleBatch& out);

}  // namespace sideswipe::render
