// Draws frames: one or more panels (a snapshot seen by a camera, with its HUD) side by side in one
// RGBA image, through an OSMesa context with a 4x multisampled framebuffer. The same panels give
// the same pixels on every call (llvmpipe is deterministic for a fixed frame size). The OpenGL part
// lives in the module libsideswipe_gl (render/gl/), opened when the first renderer is made: a
// command that never draws never loads libOSMesa and libLLVM (docs/architecture.md "The renderer
// module").
#pragma once

#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/frame_snapshot.h"
#include "render/image.h"
#include "render/presentation_geometry.h"
#include "render/scene_geometry.h"

namespace sideswipe::render {

/// One viewport of a frame: where it is, what it shows and from where.
struct Panel {
  int left_px = 0;  ///< Left edge in the frame [px].
  int top_px = 0;   ///< Top edge in the frame [px].
  Camera camera;    ///< Its width_px x height_px is the panel's size.
  FrameSnapshot frame;
  bool hud = true;  ///< Draw the heads-up display.
};

/// A rectangle of a frame [px].
struct PanelRect {
  int left_px = 0, top_px = 0, width_px = 0, height_px = 0;
};

/// `columns` x `rows` equal panels filling a `width_px` x `height_px` frame, `gap_px` between them,
/// row by row from the top left.
std::vector<PanelRect> GridLayout(int width_px, int height_px, int columns, int rows,
                                  int gap_px = 2);

struct RendererOptions {
  int samples = 4;                 ///< Multisamples per pixel (1: none).
  SceneStyle style;                ///< Colours and sizes of the scene.
  PresentationStyle presentation;  ///< The presentation view's look (kPresentation cameras).
  Rgb8 background{16, 16, 18};     ///< Colour between panels.
};

class FrameDrawer;

class FrameRenderer {
 public:
  /// A renderer for `width_px` x `height_px` frames; creates its OSMesa context (one per thread).
  /// Throws core::ModelError when the renderer module cannot be loaded (its path and the loader's
  /// reason in the message) or OSMesa cannot make the context.
  FrameRenderer(int width_px, int height_px, const RendererOptions& options = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Draws `panels` into `out` (resized to the frame, top row first).
  void Render(const std::vector<Panel>& panels, Image& out);
  /// Convenience: the panels as a new image.
  Image Render(const std::vector<Panel>& panels);

  int width() const;
  int height() const;

 private:
  std::unique_ptr<FrameDrawer> drawer_;
};

}  // namespace sideswipe::render
