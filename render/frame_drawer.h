// The interface between the renderer and its OpenGL module (render/gl/frame_drawer_gl.cpp, built
// as libsideswipe_gl and opened at run time by frame_renderer.cpp): one drawer per renderer, made
// by the module's C entry point kCreateFrameDrawerSymbol. Both sides are built from this tree with
// the same compiler and C++ library, so a C++ interface may cross the boundary.
#pragma once

#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "render/image.h"

namespace sideswipe::render {

class FrameDrawer {
 public:
  virtual ~FrameDrawer() = default;
  /// Draws `panels` into `out` (resized to the frame, top row first).
  virtual void Render(const std::vector<Panel>& panels, Image& out) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

/// The module's entry point: a new drawer, or nullptr with the reason in `error`.
using CreateFrameDrawerFn = FrameDrawer* (*)(int width_px, int height_px,
                                             const RendererOptions* options, std::string* error);
inline constexpr const char* kCreateFrameDrawerSymbol = "sideswipe_create_frame_drawer";

}  // namespace sideswipe::render
