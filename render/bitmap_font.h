// A built-in 5x7 pixel font for the heads-up display: upper-case letters (lower case is drawn as
// upper case), digits and the punctuation the HUD needs. Text is laid out as triangles in pixel
// coordinates (column right, row down), one square per lit font pixel, so it needs no texture.
#pragma once

#include <string_view>

#include "render/frame_snapshot.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {

/// Font cell: 5x7 glyph pixels plus one column and two rows of spacing.
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kCellWidth = 6;
inline constexpr int kCellHeight = 9;

/// The 7 rows of `c`'s glyph, bit 4 the leftmost pixel; unknown characters draw as '?'.
const unsigned char* GlyphRows(char c);

/// Adds `text` with its top-left corner at pixel (left_px, top_px), each font pixel a square of
/// `scale_px` screen pixels, in `color`.
void AddText(std::string_view text, double left_px, double top_px, double scale_px, Rgb8 color,
             TriangleBatch& out);

/// Width of `text` [px] at `scale_px`.
double TextWidth_px(std::string_view text, double scale_px);

}  // namespace sideswipe::render
