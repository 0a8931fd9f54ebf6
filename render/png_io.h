// PNG files through libpng: 8-bit RGBA out, as RGB when every pixel is opaque (atomically: a
// temporary beside the file, then renamed); any PNG in (palette, grey, 16-bit and alpha-less files
// are converted to 8-bit RGBA).
#pragma once

#include <filesystem>

#include "render/image.h"

namespace sideswipe::render {

/// Writes `image` to `path`. `compression_level` 0-9 (zlib; 1 is fast, 6 libpng's default).
/// Throws core::InputError when the file cannot be written.
void WritePng(const std::filesystem::path& path, const Image& image, int compression_level = 6);

/// Reads the PNG at `path` as 8-bit RGBA. Throws core::InputError when it is missing or no PNG.
Image ReadPng(const std::filesystem::path& path);

}  // namespace sideswipe::render
