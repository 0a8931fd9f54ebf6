// Marker centroids (see marker_finder.h): one pass over the image, integer sums per colour.
#include "render/marker_finder.h"

#include <algorithm>
#include <cstdlib>

#include "render/marker_palette.h"

namespace sideswipe::render {

std::array<Rgb8, 4> RendererMarkerColors() {
  return {kBulletFrontMarker, kBulletRearMarker, kTargetFrontMarker, kTargetRearMarker};
}

std::array<MarkerObservation, 4> FindMarkers(const Image& image, const std::array<Rgb8, 4>& colors,
                                             const MarkerFinderOptions& options) {
  std::array<long long, 4> sum_col{}, sum_row{}, count{};
  const int tol = options.color_tolerance;
  for (int row = 0; row < image.height; ++row) {
    const std::uint8_t* p = &image.rgba[static_cast<std::size_t>(row) * image.width * 4];
    for (int col = 0; col < image.width; ++col, p += 4) {
      // Marker colours are saturated (one channel 255, one 0): grey-ish pixels cannot match.
      const int hi = std::max({p[0], p[1], p[2]});
      const int lo = std::min({p[0], p[1], p[2]});
      if (hi - lo < 255 - 2 * tol) continue;
      for (int k = 0; k < 4; ++k) {
        const Rgb8& m = colors[k];
        if (std::abs(p[0] - m.r) <= tol && std::abs(p[1] - m.g) <= tol &&
            std::abs(p[2] - m.b) <= tol) {
          sum_col[k] += col;
          sum_row[k] += row;
          ++count[k];
          break;
        }
      }
    }
  }
  std::array<MarkerObservation, 4> out;
  for (int k = 0; k < 4; ++k) {
    out[k].pixel_count = static_cast<int>(count[k]);
    if (count[k] < options.min_pixels) continue;
    out[k].found = true;
    out[k].column_px = static_cast<double>(sum_col[k]) / count[k] + 0.5;
    out[k].row_px = static_cast<double>(sum_row[k]) / count[k] + 0.5;
  }
  return out;
}

}  // namespace sideswipe::render
