// PNG reading and writing with libpng (see png_io.h). libpng reports errors by longjmp; every
// libpng call sits in a function whose only automatic objects are trivial, and errors are turned
// into exceptions after the jump.
#include "render/png_io.h"

#include <png.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/errors.h"

namespace sideswipe::render {
namespace {

/// Closes the FILE on every path.
struct FileCloser {
  std::FILE* file;
  ~FileCloser() {
    if (file) std::fclose(file);
  }
};

/// Every pixel fully opaque (the renderer's frames): the file is written as RGB, a quarter less.
bool Opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

/// Returns false on a libpng error.
bool WritePngStream(std::FILE* file, const Image& image, int compression_level, bool opaque,
                    png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, compression_level);
  png_set_filter(png, 0, compression_level <= 1 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, image.width, image.height, 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows);
  png_write_png(png, info, opaque ? PNG_TRANSFORM_STRIP_FILLER_AFTER : PNG_TRANSFORM_IDENTITY,
                nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

/// Reads into `image`; returns false on a libpng error.
bool ReadPngStream(std::FILE* file, Image& image) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const png_byte color = png_get_color_type(png, info);
  const png_byte depth = png_get_bit_depth(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_strip_16(png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (!(color & PNG_COLOR_MASK_ALPHA)) png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.assign(static_cast<std::size_t>(image.width) * image.height * 4, 0);
  for (int row = 0; row < image.height; ++row) {
    png_read_row(png, &image.rgba[static_cast<std::size_t>(row) * image.width * 4], nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void WritePng(const std::filesystem::path& path, const Image& image, int compression_level) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int row = 0; row < image.height; ++row) {
    rows[row] = const_cast<png_bytep>(&image.rgba[static_cast<std::size_t>(row) * image.width * 4]);
  }
  bool ok = false;
  {
    FileCloser file{std::fopen(temporary.c_str(), "wb")};
    if (!file.file) throw core::InputError(path.string() + ": cannot write (folder missing?)");
    ok = WritePngStream(file.file, image, compression_level, Opaque(image), rows.data());
    ok = ok && std::fflush(file.file) == 0;
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(temporary, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(temporary, ec);
    throw core::InputError(path.string() + ": writing the PNG failed");
  }
}

Image ReadPng(const std::filesystem::path& path) {
  FileCloser file{std::fopen(path.c_str(), "rb")};
  if (!file.file) throw core::InputError(path.string() + ": cannot open the PNG file");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, file.file) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw core::InputError(path.string(), "its first bytes", "a PNG file");
  }
  std::rewind(file.file);
  Image image;
  if (!ReadPngStream(file.file, image)) {
    throw core::InputError(path.string() + ": the PNG file is damaged");
  }
  return image;
}

}  // namespace sideswipe::render
