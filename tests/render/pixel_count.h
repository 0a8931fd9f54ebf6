// Test helper: how many pixels of an image are within `tolerance` of a colour in every channel.
#pragma once

#include <cstdlib>

#include "render/image.h"

namespace sideswipe::testing {

inline int CountNear(const render::Image& image, render::Rgb8 color, int tolerance) {
  int n = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const render::Rgb8 p = image.At(col, row);
      if (std::abs(p.r - color.r) <= tolerance && std::abs(p.g - color.g) <= tolerance &&
          std::abs(p.b - color.b) <= tolerance) {
        ++n;
      }
    }
  }
  return n;
}

}  // namespace sideswipe::testing
