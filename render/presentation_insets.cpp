// The presentation view's insets (see presentation_insets.h).
#include "render/presentation_insets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/bitmap_font.h"
#include "render/vehicle_mesh.h"

namespace sideswipe::render {
namespace {

using Eigen::Vector3d;

constexpr double kFovY_deg = 14.0;             ///< Telephoto: nearly a parallel projection.
constexpr double kDamageElevation_deg = 12.0;  ///< Low: the side square on, the ruler still seen.
constexpr double kRollElevation_deg = 3.0;     ///< About eye height from the road behind.
constexpr int kMinPanelWidth_px = 480;         ///< Narrower panels get no insets.
constexpr double kDeg_per_rad = 180.0 / M_PI;

/// Pixel size of the inset's title font for a `height_px` tall inset [px].
double TitleScale(int height_px) { return std::max(1.0, std::floor(height_px / 80.0)); }

/// Distance from which a `half_width_m` x `half_height_m` target fills `camera_w` x `camera_h`
/// with a margin, at vertical field of view kFovY_deg [m].
double FitDistance_m(double half_width_m, double half_height_m, int w_px, int h_px) {
  const double t = std::tan(0.5 * kFovY_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(w_px) / h_px;
  return std::max(half_width_m / (t * aspect), half_height_m / t);
}

Camera DamageCamera(const FrameSnapshot& frame, int w_px, int h_px) {
  const VehicleSnapshot& t = frame.target;
  const BodyPose pose(t, false);
  const double side = frame.road.struck_side_sign < 0 ? -1.0 : 1.0;
  const double mid_x = 0.5 * (t.front_x_m + t.rear_x_m);
  // Room for the title band above (an eighth of the inset) and the ruler below: the body fills
  // about 80 % of the width or 65 % of the height.
  const Vector3d focus = pose.At(mid_x, side * 0.5 * t.width_m, 0.5 * t.height_m);
  const double d = FitDistance_m(0.62 * t.length_m, 0.77 * t.height_m, w_px, h_px);
  const double el = kDamageElevation_deg * M_PI / 180.0;
  const Vector3d out = pose.Direction(0, side, 0);
  const Vector3d eye = focus + d * (std::cos(el) * out + std::sin(el) * Vector3d(0, 0, -1));
  Camera c = PerspectiveCamera(eye, focus, kFovY_deg * M_PI / 180.0, w_px, h_px);
  c.kind = ViewKind::kPresentation;
  return c;
}

Camera RollCamera(const FrameSnapshot& frame, int w_px, int h_px) {
  const VehicleSnapshot& a = frame.bullet;
  const VehicleSnapshot& b = frame.target;
  const Vector3d along(std::cos(frame.road.heading_rad), std::sin(frame.road.heading_rad), 0.0);
  const Vector3d right(-along.y(), along.x(), 0.0);
  // Lateral span of both bodies across the road, and the taller roof.
  const double da = (Vector3d(a.x_m, a.y_m, 0) - Vector3d(b.x_m, b.y_m, 0)).dot(right);
  const double lo = std::min(da - 0.5 * a.width_m, -0.5 * b.width_m);
  const double hi = std::max(da + 0.5 * a.width_m, 0.5 * b.width_m);
  const double roof_m = std::max(a.height_m, b.height_m);
  const Vector3d focus =
      Vector3d(b.x_m, b.y_m, 0) + 0.5 * (lo + hi) * right + Vector3d(0, 0, -0.55 * roof_m);
  // Fitted at the rearmost bumper, which is nearest the camera.
  const double s_a = (Vector3d(a.x_m, a.y_m, 0) - Vector3d(b.x_m, b.y_m, 0)).dot(along);
  const double rear_m = std::min(s_a + a.rear_x_m, b.rear_x_m);
  const double d = FitDistance_m(0.5 * (hi - lo) + 0.4, 0.8 * roof_m, w_px, h_px) - rear_m;
  const double el = kRollElevation_deg * M_PI / 180.0;
  const Vector3d eye = focus + d * (-std::cos(el) * along + std::sin(el) * Vector3d(0, 0, -1));
  Camera c = PerspectiveCamera(eye, focus, kFovY_deg * M_PI / 180.0, w_px, h_px);
  c.kind = ViewKind::kPresentation;
  return c;
}

/// 1 m blocks on the ground along the target's struck side, from its front bumper back.
void AddSideRuler(const FrameSnapshot& frame, const PresentationStyle& style, TriangleBatch& out) {
  const VehicleSnapshot& t = frame.target;
  const BodyPose pose(t, false);
  const double side = frame.road.struck_side_sign < 0 ? -1.0 : 1.0;
  const double y0 = side * (0.5 * t.width_m + 0.20), y1 = side * (0.5 * t.width_m + 0.55);
  constexpr double kLift_m = 0.012;
  int k = 0;
  for (double x = t.front_x_m; x > t.rear_x_m + 1e-9; x -= 1.0, ++k) {
    const double x1 = std::max(x - 1.0, t.rear_x_m);
    out.AddQuad(pose.At(x, y0, kLift_m), pose.At(x1, y0, kLift_m), pose.At(x1, y1, kLift_m),
                pose.At(x, y1, kLift_m), k % 2 ? style.scale_light : style.scale_dark);
  }
}

}  // namespace

std::vector<Inset> PresentationInsets(const FrameSnapshot& frame, int width_px, int height_px,
                                      const InsetStyle& style) {
  std::vector<Inset> insets;
  if (width_px < kMinPanelWidth_px) return insets;
  const int w = static_cast<int>(std::lround(style.width_fraction * width_px));
  const int h = static_cast<int>(std::lround(w / std::max(style.aspect, 0.5)));
  const int margin = std::max(4, width_px / 120);
  int top = margin;
  auto add = [&](InsetKind kind) {
    if (top + h > height_px - margin) return;
    Inset inset;
    inset.kind = kind;
    inset.rect = {margin, top, w, h};
    inset.border_px = std::max(1, width_px / 800);
    inset.camera = kind == InsetKind::kDamage ? DamageCamera(frame, w, h) : RollCamera(frame, w, h);
    insets.push_back(inset);
    top += h + margin;
  };
  if (style.damage) add(InsetKind::kDamage);
  if (style.roll && frame.run_has_roll) add(InsetKind::kRoll);
  return insets;
}

void BuildInsetGeometry(const FrameSnapshot& frame, const Inset& inset,
                        const PresentationStyle& style, TriangleBatch& out) {
  AddPresentationGround(frame, inset.camera, style, out);
  AddVehicleShadow(frame.target, style, out);
  LitMesh mesh(out, style.lighting);
  AddVehicleMesh(frame.target, style.look, mesh);
  AddDamageTrace(frame, style, mesh);
  if (inset.kind == InsetKind::kDamage) {
    AddSideRuler(frame, style, out);
  } else {
    AddVehicleShadow(frame.bullet, style, out);
    AddVehicleMesh(frame.bullet, style.look, mesh);
  }
}

double DamageTraceLength_m(const FrameSnapshot& frame) {
  const std::vector<Point2>& trace = frame.contact.damage_trace_target_m;
  if (trace.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(
      trace.begin(), trace.end(), [](const Point2& a, const Point2& b) { return a.x < b.x; });
  return hi->x - lo->x;
}

std::string InsetTitle(const FrameSnapshot& frame, InsetKind kind) {
  char line[160];
  if (kind == InsetKind::kDamage) {
    std::snprintf(line, sizeof line, "TARGET %s SIDE, BULLET NOT DRAWN   SCRAPE %.2f M",
                  frame.road.struck_side_sign < 0 ? "LEFT" : "RIGHT", DamageTraceLength_m(frame));
  } else {
    std::snprintf(line, sizeof line, "FROM BEHIND   ROLL: BULLET %+.1f DEG, TARGET %+.1f DEG",
                  frame.bullet.roll_rad * kDeg_per_rad, frame.target.roll_rad * kDeg_per_rad);
  }
  return line;
}

void BuildInsetLabel(const FrameSnapshot& frame, const Inset& inset, TriangleBatch& out) {
  const std::string title = InsetTitle(frame, inset.kind);
  const double w = inset.rect.width_px;
  double s = TitleScale(inset.rect.height_px);
  while (s > 1.0 && TextWidth_px(title, s) > w - 4.0 * s) s -= 1.0;
  const double band_h = (kGlyphHeight + 4) * s;
  out.AddQuad({0.0, 0.0, 0.0}, {w, 0.0, 0.0}, {w, band_h, 0.0}, {0.0, band_h, 0.0},
              Rgb8{10, 12, 16}, 175);
  AddText(title, 2.0 * s, 2.0 * s, s, Rgb8{240, 240, 240}, out);
}

}  // namespace sideswipe::render
