// The colours the digitiser looks for: two roof markers per vehicle, four distinct saturated
// colours that no other drawn element uses (bodies, ground, grid, trace, arrow and HUD stay far
// from them in RGB), so a marker is found from pixels alone.
#pragma once

#include "render/frame_snapshot.h"

namespace sideswipe::render {

/// Bullet front roof marker: magenta.
inline constexpr Rgb8 kBulletFrontMarker{255, 0, 255};
/// Bullet rear roof marker: cyan.
inline constexpr Rgb8 kBulletRearMarker{0, 255, 255};
/// Target front roof marker: yellow.
inline constexpr Rgb8 kTargetFrontMarker{255, 255, 0};
/// Target rear roof marker: green.
inline constexpr Rgb8 kTargetRearMarker{0, 255, 0};

}  // namespace sideswipe::render
