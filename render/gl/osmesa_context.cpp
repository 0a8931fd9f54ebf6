// OSMesa context (see osmesa_context.h).
#include "render/gl/osmesa_context.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>

#include <string>

#include "core/errors.h"

namespace sideswipe::render {

OsmesaContext::OsmesaContext(int width_px, int height_px)
    : width_px_(width_px), height_px_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 8192 || height_px > 8192) {
    throw core::InputError("frame size", std::to_string(width_px) + "x" + std::to_string(height_px),
                           "1 to 8192 pixels each way");
  }
  buffer_.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context) throw core::ModelError("OSMesa: cannot create an offscreen GL context");
  context_ = context;
  MakeCurrent();
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_px_, height_px_)) {
    throw core::ModelError("OSMesa: cannot bind the offscreen context");
  }
}

}  // namespace sideswipe::render
