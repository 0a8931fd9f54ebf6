// An offscreen OpenGL context on OSMesa (llvmpipe), RAII: created and made current on
// construction, destroyed with the object. OSMesaCreateContextExt gives a 4.5 compatibility
// context, so fixed-function drawing works; the colour buffer is ours, RGBA, bottom row first.
// Never link libGL beside it (docs/toolchain.md).
#pragma once

#include <cstdint>
#include <vector>

namespace sideswipe::render {

class OsmesaContext {
 public:
  /// Creates a `width_px` x `height_px` context with a 24-bit depth buffer and makes it current
  /// on this thread. Throws core::ModelError when OSMesa cannot create or bind it.
  OsmesaContext(int width_px, int height_px);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Binds the context to this thread again (after another context was current).
  void MakeCurrent();
  int width() const { return width_px_; }
  int height() const { return height_px_; }
  /// The default framebuffer's colour: RGBA bytes, bottom row first; valid after glFinish.
  const std::uint8_t* pixels() const { return buffer_.data(); }

 private:
  void* context_ = nullptr;  ///< OSMesaContext (kept opaque so this header needs no GL).
  int width_px_ = 0;
  int height_px_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace sideswipe::render
