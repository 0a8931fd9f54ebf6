// An 8-bit RGBA image, top row first (the orientation of PNG files and of pixel coordinates in
// camera.h), and its content hash for determinism tests.
#pragma once

#include <cstdint>
#include <vector>

#include "render/frame_snapshot.h"

namespace sideswipe::render {

struct Image {
  int width = 0;                   ///< [px]
  int height = 0;                  ///< [px]
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, row-major, top row first.

  Image() = default;
  Image(int width_px, int height_px)
      : width(width_px),
        height(height_px),
        rgba(static_cast<std::size_t>(width_px) * height_px * 4, 0) {}

  /// Colour of pixel (column, row).
  Rgb8 At(int column, int row) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(row) * width + column) * 4];
    return {p[0], p[1], p[2]};
  }
};

/// 64-bit FNV-1a hash of the size and pixels.
std::uint64_t HashImage(const Image& image);

}  // namespace sideswipe::render
