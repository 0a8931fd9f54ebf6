// The OSMesa drawing of frames (see frame_drawer.h): the one part of the renderer that calls
// OpenGL, built as the module libsideswipe_gl that frame_renderer.cpp opens at run time, so only
// the commands that draw load libOSMesa and libLLVM (docs/architecture.md "The renderer module").
// Each panel: its viewport and scissor, the camera's projection * view as the projection matrix,
// the scene's triangles from client vertex arrays with depth test, then the HUD in pixel
// coordinates with blending. The multisampled framebuffer is resolved by a small averaging shader
// into OSMesa's buffer, which is bottom row first; the image is flipped while it is copied out.

// osmesa.h (with GL/gl.h) must come before glext.h.
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
// Extension prototypes (framebuffers, shaders): libOSMesa exports every GL entry point.
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>

#include "core/errors.h"
#include "render/caption_overlay.h"
#include "render/frame_drawer.h"
#include "render/gl/osmesa_context.h"
#include "render/hud_overlay.h"
#include "render/presentation_insets.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {
namespace {

/// Shader program averaging `samples` samples of a multisample texture per pixel.
GLuint BuildResolveProgram(int samples) {
  const std::string vertex = "#version 130\nvoid main() { gl_Position = gl_Vertex; }\n";
  const std::string fragment =
      "#version 150\nuniform sampler2DMS colors;\nout vec4 color;\nvoid main() {\n"
      "  ivec2 p = ivec2(gl_FragCoord.xy);\n  vec4 sum = vec4(0.0);\n"
      "  for (int i = 0; i < " +
      std::to_string(samples) +
      "; ++i) sum += texelFetch(colors, p, i);\n"
      "  color = sum / " +
      std::to_string(samples) + ".0;\n}\n";
  auto compile = [](GLenum kind, const std::string& source) {
    const GLuint shader = glCreateShader(kind);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {};
      glGetShaderInfoLog(shader, sizeof log, nullptr, log);
      throw core::ModelError(std::string("OSMesa: resolve shader does not compile: ") + log);
    }
    return shader;
  };
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw core::ModelError("OSMesa: resolve shader does not link");
  glUseProgram(program);
  glUniform1i(glGetUniformLocation(program, "colors"), 0);
  glUseProgram(0);
  return program;
}

class OsmesaFrameDrawer final : public FrameDrawer {
 public:
  OsmesaContext context;
  RendererOptions options;
  GLuint framebuffer = 0;
  GLuint color_texture = 0;
  GLuint depth_buffer = 0;
  GLuint resolve_program = 0;
  TriangleBatch batch;

  OsmesaFrameDrawer(int width_px, int height_px, const RendererOptions& opts)
      : context(width_px, height_px), options(opts) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int samples = std::clamp(options.samples, 1, std::max(1, max_samples));
    if (samples > 1) {
      glGenFramebuffers(1, &framebuffer);
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
      glGenTextures(1, &color_texture);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, color_texture);
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width_px, height_px,
                              GL_TRUE);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                             color_texture, 0);
      glGenRenderbuffers(1, &depth_buffer);
      glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width_px,
                                       height_px);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw core::ModelError("OSMesa: the multisampled framebuffer is incomplete");
      }
      glEnable(GL_MULTISAMPLE);
      resolve_program = BuildResolveProgram(samples);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glDepthFunc(GL_LEQUAL);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }

  ~OsmesaFrameDrawer() override {
    if (framebuffer) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &framebuffer);
      glDeleteTextures(1, &color_texture);
      glDeleteRenderbuffers(1, &depth_buffer);
      glDeleteProgram(resolve_program);
    }
  }

  /// Averages the samples of each pixel into OSMesa's buffer by drawing one full-frame quad (on
  /// llvmpipe several times faster than glBlitFramebuffer's resolve).
  void Resolve(int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(resolve_program);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, color_texture);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glDisableClientState(GL_COLOR_ARRAY);
    const float quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0};
    glVertexPointer(3, GL_FLOAT, 0, quad);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glEnableClientState(GL_COLOR_ARRAY);
    glUseProgram(0);
  }

  void Draw(const TriangleBatch& triangles) {
    const std::vector<Vertex>& v = triangles.vertices();
    if (v.empty()) return;
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v[0].r);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  }

  void DrawPanel(const Panel& panel) {
    const int w = panel.camera.width_px;
    const int h = panel.camera.height_px;
    // GL's window origin is the bottom-left corner.
    const int y_gl = context.height() - panel.top_px - h;
    glViewport(panel.left_px, y_gl, w, h);
    glScissor(panel.left_px, y_gl, w, h);
    glEnable(GL_SCISSOR_TEST);
    // The frame's clear already reset the depth of every panel. Straight from above, the ground
    // fills the whole panel: a clear to its colour replaces the full-panel quad (scene_geometry.h),
    // a fill llvmpipe does per tile without shading four samples a pixel.
    if (panel.camera.kind == ViewKind::kOverhead) {
      const Rgb8 g = options.style.ground;
      glClearColor(g.r / 255.0f, g.g / 255.0f, g.b / 255.0f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glMatrixMode(GL_PROJECTION);
    const Eigen::Matrix4d clip_from_world = panel.camera.projection * panel.camera.view;
    glLoadMatrixd(clip_from_world.data());
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    const bool presentation = panel.camera.kind == ViewKind::kPresentation;
    batch.clear();
    if (presentation) {
      BuildPresentationGeometry(panel.frame, panel.camera, options.presentation, batch);
    } else {
      BuildSceneGeometry(panel.frame, panel.camera, options.style, batch);
    }
    Draw(batch);
    if (panel.hud) {
      glDisable(GL_DEPTH_TEST);
      glEnable(GL_BLEND);
      glLoadIdentity();
      glOrtho(0.0, w, h, 0.0, -1.0, 1.0);
      batch.clear();
      if (presentation) {
        BuildCaptionGeometry(panel.frame, panel.camera, options.presentation, batch);
      } else {
        BuildHudGeometry(panel.frame.hud, w, h, batch);
      }
      Draw(batch);
    }
    if (presentation) {
      for (const Inset& inset :
           PresentationInsets(panel.frame, w, h, options.presentation.insets)) {
        DrawInset(panel, inset);
      }
    }
    glDisable(GL_SCISSOR_TEST);
  }

  /// Fills the current viewport with `color` at the far depth, whatever the depth there: a clear
  /// drawn as a quad, since a scissored glClear in the middle of a frame may make llvmpipe flush
  /// the tiles drawn so far (on the loaded machine the two were within the noise, docs/rendering.md
  /// "Speed").
  void FillViewportFar(Rgb8 color) {
    constexpr double kFar = 0.99999;  // beyond any scene depth (far plane 300 m), inside the clip
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    batch.clear();
    batch.AddQuad({-1, -1, kFar}, {1, -1, kFar}, {1, 1, kFar}, {-1, 1, kFar}, color);
    Draw(batch);
    glDepthFunc(GL_LEQUAL);
  }

  /// An inset over the panel (presentation_insets.h): its border and backdrop filled, the depth
  /// reset there, its scene, then its title band.
  void DrawInset(const Panel& panel, const Inset& inset) {
    const PanelRect& r = inset.rect;
    const int left = panel.left_px + r.left_px;
    const int y_gl = context.height() - (panel.top_px + r.top_px) - r.height_px;
    const int b = inset.border_px;
    glViewport(left - b, y_gl - b, r.width_px + 2 * b, r.height_px + 2 * b);
    glScissor(left - b, y_gl - b, r.width_px + 2 * b, r.height_px + 2 * b);
    FillViewportFar(options.presentation.insets.frame);
    glViewport(left, y_gl, r.width_px, r.height_px);
    glScissor(left, y_gl, r.width_px, r.height_px);
    FillViewportFar(options.presentation.sky_horizon);
    glViewport(left, y_gl, r.width_px, r.height_px);
    glMatrixMode(GL_PROJECTION);
    const Eigen::Matrix4d clip_from_world = inset.camera.projection * inset.camera.view;
    glLoadMatrixd(clip_from_world.data());
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    batch.clear();
    BuildInsetGeometry(panel.frame, inset, options.presentation, batch);
    Draw(batch);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glLoadIdentity();
    glOrtho(0.0, r.width_px, r.height_px, 0.0, -1.0, 1.0);
    batch.clear();
    BuildInsetLabel(panel.frame, inset, batch);
    Draw(batch);
  }

  void Render(const std::vector<Panel>& panels, Image& out) override {
    context.MakeCurrent();
    const int width = context.width();
    const int height = context.height();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    const Rgb8 bg = options.background;
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Panel& panel : panels) DrawPanel(panel);
    if (framebuffer) Resolve(width, height);
    glFinish();
    if (out.width != width || out.height != height) out = Image(width, height);
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
    const std::uint8_t* pixels = context.pixels();
    for (int row = 0; row < height; ++row) {
      std::memcpy(&out.rgba[row * row_bytes], pixels + (height - 1 - row) * row_bytes, row_bytes);
    }
  }
  int width() const override { return context.width(); }
  int height() const override { return context.height(); }
};

}  // namespace

}  // namespace sideswipe::render

extern "C" sideswipe::render::FrameDrawer* sideswipe_create_frame_drawer(
    int width_px, int height_px, const sideswipe::render::RendererOptions* options,
    std::string* error) {
  try {
    return new sideswipe::render::OsmesaFrameDrawer(width_px, height_px, *options);
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
}
