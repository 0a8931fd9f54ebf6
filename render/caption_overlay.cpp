// The presentation caption (see caption_overlay.h).
#include "render/caption_overlay.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/bitmap_font.h"

namespace sideswipe::render {
namespace {

constexpr double kDeg_per_rad = 180.0 / M_PI;

std::string Line(const char* format, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, values...);
  return buffer;
}

void Box(double x0, double y0, double x1, double y1, TriangleBatch& out) {
  out.AddQuad({x0, y0, 0.0}, {x1, y0, 0.0}, {x1, y1, 0.0}, {x0, y1, 0.0}, Rgb8{10, 12, 16}, 175);
}

/// Font pixel size [px] for `text` to fit `width_px`, at most `largest`.
double FitScale(const std::string& text, double width_px, double largest) {
  const double unit = std::max(TextWidth_px(text, 1.0), 1.0);
  return std::max(1.0, std::min(largest, std::floor(width_px / unit)));
}

}  // namespace

std::vector<std::string> CaptionLines(const FrameSnapshot& frame, const PresentationStyle& style) {
  const HudValues& h = frame.hud;
  const double f_kN = frame.contact.active
                          ? 1e-3 * std::hypot(frame.contact.force_on_target_inertial_N.x,
                                              frame.contact.force_on_target_inertial_N.y)
                          : 0.0;
  return {
      Line("%s   T = %.3f S   BULLET %.1f KM/H   TARGET %.1f KM/H", h.title.c_str(), h.t_s,
           h.bullet_speed_kph, h.target_speed_kph),
      Line("CONTACT FORCE %.2f KN   ROLL: BULLET %+.1f DEG, TARGET %+.1f DEG (RIGHT SIDE DOWN +)",
           f_kN, frame.bullet.roll_rad * kDeg_per_rad, frame.target.roll_rad * kDeg_per_rad),
      Line("ORANGE ARROW: CONTACT FORCE ON THE TARGET, 1 M PER %.1f KN.  YELLOW BAND: DAMAGE TRACE."
           "  GROUND BAR: %.0f M IN 1 M BLOCKS.  LANES %.1f M (DRAWN, NOT SURVEYED).",
           1e-3 * style.arrow_N_per_m, style.scale_bar_m, frame.road.lane_width_m)};
}

void BuildCaptionGeometry(const FrameSnapshot& frame, const Camera& camera,
                          const PresentationStyle& style, TriangleBatch& out) {
  const double w = camera.width_px, h = camera.height_px;
  const std::vector<std::string> lines = CaptionLines(frame, style);
  // Values at one font pixel per 270 rows, the key smaller; each shrunk to fit the width.
  const double big = std::max(1.0, std::floor(h / 270.0));
  const double pad = 2.0 * big;
  std::vector<double> scales;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double largest = i + 1 < lines.size() ? big : std::max(1.0, std::floor(0.5 * big));
    scales.push_back(FitScale(lines[i], w - 2.0 * pad, largest));
  }
  double band_h = pad;
  for (double s : scales) band_h += kCellHeight * s;
  Box(0.0, h - band_h, w, h, out);
  double top = h - band_h + pad;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Rgb8 color = i + 1 < lines.size() ? Rgb8{240, 240, 240} : Rgb8{200, 204, 210};
    AddText(lines[i], pad, top, scales[i], color, out);
    top += kCellHeight * scales[i];
  }
  // Name tags above the roofs.
  for (const VehicleSnapshot* v : {&frame.bullet, &frame.target}) {
    const Eigen::Vector3d roof(v->x_m, v->y_m, -(v->height_m + 0.1));
    const Eigen::Vector4d clip =
        camera.projection * camera.view * Eigen::Vector4d(roof.x(), roof.y(), roof.z(), 1.0);
    if (!(clip.w() > 0.0)) continue;
    const Eigen::Vector2d px = camera.ProjectToPixel(roof);
    std::string name = v->label;
    std::transform(name.begin(), name.end(), name.begin(), ::toupper);
    const double s = std::max(1.0, big - 1.0);
    const double tw = TextWidth_px(name, s), th = kGlyphHeight * s;
    const double x0 = px.x() - 0.5 * tw, y0 = px.y() - th;
    if (x0 < 0 || y0 < 0 || x0 + tw > w || px.y() > h - band_h) continue;
    Box(x0 - s * 2, y0 - s * 2, x0 + tw + s * 2, y0 + th + s * 2, out);
    AddText(name, x0, y0, s, Rgb8{240, 240, 240}, out);
  }
}

}  // namespace sideswipe::render
