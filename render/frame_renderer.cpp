// The renderer's shell (see frame_renderer.h): panel layout, and the drawer made by the OpenGL
// module, which is opened once per process on first use.
#include "render/frame_renderer.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "core/errors.h"
#include "render/frame_drawer.h"

namespace sideswipe::render {

std::vector<PanelRect> GridLayout(int width_px, int height_px, int columns, int rows, int gap_px) {
  std::vector<PanelRect> rects;
  const int w = (width_px - (columns - 1) * gap_px) / columns;
  const int h = (height_px - (rows - 1) * gap_px) / rows;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      rects.push_back({c * (w + gap_px), r * (h + gap_px), w, h});
    }
  }
  return rects;
}

namespace {

#ifndef SIDESWIPE_GL_MODULE_PATH
#define SIDESWIPE_GL_MODULE_PATH "libsideswipe_gl.so"
#endif

/// The module's entry point; opens the module on the first call. Its path: SIDESWIPE_GL_MODULE
/// from the environment, else the module this build made.
CreateFrameDrawerFn CreateFunction() {
  static std::once_flag once;
  static CreateFrameDrawerFn create = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    const char* given = std::getenv("SIDESWIPE_GL_MODULE");
    const std::string path = given && *given ? given : SIDESWIPE_GL_MODULE_PATH;
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      failure = "renderer: cannot load the OpenGL module " + path + " (" + dlerror() +
                "); build the sideswipe_gl target or set SIDESWIPE_GL_MODULE to its path";
      return;
    }
    create = reinterpret_cast<CreateFrameDrawerFn>(dlsym(module, kCreateFrameDrawerSymbol));
    if (!create) failure = "renderer: " + path + " has no " + kCreateFrameDrawerSymbol;
  });
  if (!create) throw core::ModelError(failure);
  return create;
}

}  // namespace

FrameRenderer::FrameRenderer(int width_px, int height_px, const RendererOptions& options) {
  std::string error;
  drawer_.reset(CreateFunction()(width_px, height_px, &options, &error));
  if (!drawer_) throw core::ModelError(error);
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::Render(const std::vector<Panel>& panels, Image& out) {
  drawer_->Render(panels, out);
}

Image FrameRenderer::Render(const std::vector<Panel>& panels) {
  Image out;
  Render(panels, out);
  return out;
}

int FrameRenderer::width() const { return drawer_->width(); }
int FrameRenderer::height() const { return drawer_->height(); }

}  // namespace sideswipe::render
