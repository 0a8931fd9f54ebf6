// Image hash (see image.h).
#include "render/image.h"

namespace sideswipe::render {

std::uint64_t HashImage(const Image& image) {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](std::uint8_t byte) {
    hash ^= byte;
    hash *= 1099511628211ull;
  };
  for (int v : {image.width, image.height}) {
    for (int i = 0; i < 4; ++i) mix(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  for (std::uint8_t byte : image.rgba) mix(byte);
  return hash;
}

}  // namespace sideswipe::render
