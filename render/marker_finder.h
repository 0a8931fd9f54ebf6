// Step one of the digitiser: the roof markers in one overhead frame, from its pixels alone. A pixel
// belongs to a marker when every channel is within a tolerance of the marker's colour (marker
// colours are saturated and used by nothing else, marker_palette.h); the marker's position is the
// centroid of its pixels. Antialiased edge pixels pass or fail the test the same way all around a
// disk, so the centroid stays at the disk's centre.
#pragma once

#include <array>

#include "render/frame_snapshot.h"
#include "render/image.h"

namespace sideswipe::render {

/// One marker in one frame.
struct MarkerObservation {
  bool found = false;
  double column_px = 0.0;  ///< Centroid column (pixel centres at i + 0.5) [px].
  double row_px = 0.0;     ///< Centroid row [px].
  int pixel_count = 0;     ///< Pixels that matched.
};

struct MarkerFinderOptions {
  int color_tolerance = 60;  ///< Largest per-channel difference from the marker colour [0-255].
  int min_pixels = 3;        ///< Fewer matching pixels: not found.
};

/// The four markers (bullet front, bullet rear, target front, target rear) of `colors` in `image`.
std::array<MarkerObservation, 4> FindMarkers(const Image& image, const std::array<Rgb8, 4>& colors,
                                             const MarkerFinderOptions& options = {});

/// The marker colours of the renderer, in FindMarkers' order.
std::array<Rgb8, 4> RendererMarkerColors();

}  // namespace sideswipe::render
