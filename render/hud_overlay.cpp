// HUD layout (see hud_overlay.h).
#include "render/hud_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/bitmap_font.h"

namespace sideswipe::render {
namespace {

std::string Printf(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

std::vector<std::string> HudLines(const HudValues& hud) {
  return {hud.title, Printf("T %6.3f S", hud.t_s),
          Printf("BULLET %5.2f KM/H", hud.bullet_speed_kph),
          Printf("TARGET %5.2f KM/H", hud.target_speed_kph),
          Printf("TARGET AX %+5.2f G", hud.target_ax_g)};
}

void BuildHudGeometry(const HudValues& hud, int width_px, int height_px, TriangleBatch& out) {
  // One font pixel per 240 rows of panel, at least one screen pixel.
  const double scale = std::max(1.0, std::floor(height_px / 240.0));
  const std::vector<std::string> lines = HudLines(hud);
  double text_w = 0.0;
  for (const std::string& line : lines) text_w = std::max(text_w, TextWidth_px(line, scale));
  const double pad = 3.0 * scale;
  const double box_w = std::min(text_w + 2.0 * pad, static_cast<double>(width_px));
  const double box_h = lines.size() * kCellHeight * scale + 2.0 * pad - 2.0 * scale;
  out.AddQuad({0.0, 0.0, 0.0}, {box_w, 0.0, 0.0}, {box_w, box_h, 0.0}, {0.0, box_h, 0.0},
              Rgb8{10, 12, 16}, 170);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    AddText(lines[i], pad, pad + i * kCellHeight * scale, scale, Rgb8{235, 235, 235}, out);
  }
}

}  // namespace sideswipe::render
