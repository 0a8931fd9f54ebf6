// PNG frame writer tests: frames written on two threads read back pixel for pixel (an opaque frame
// goes out as RGB and comes back as RGBA with alpha 255); a frame that cannot be written makes
// Finish throw the input error naming its file.
#include "render/png_frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.h"
#include "render/png_io.h"
#include "tests/scratch_folder.h"

namespace sideswipe::render {
namespace {

namespace fs = std::filesystem;

Image Pattern(int seed) {
  Image image(37, 21);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    image.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>((i * 7 + seed * 13) % 251);
  }
  return image;
}

TEST(PngFrameWriterTest, FramesWrittenOnTwoThreadsReadBackPixelForPixel) {
  const fs::path dir = sideswipe::testing::FreshScratchFolder("png_frame_writer");
  {
    PngFrameWriter writer(2, 1);
    for (int k = 0; k < 6; ++k) writer.Write(dir / ("f" + std::to_string(k) + ".png"), Pattern(k));
    writer.Finish();
  }
  for (int k = 0; k < 6; ++k) {
    const Image back = ReadPng(dir / ("f" + std::to_string(k) + ".png"));
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 21);
    EXPECT_EQ(back.rgba, Pattern(k).rgba) << k;
  }
  // A translucent pixel keeps the file RGBA, and its alpha.
  Image translucent = Pattern(1);
  translucent.rgba[3] = 100;
  WritePng(dir / "alpha.png", translucent, 1);
  EXPECT_EQ(ReadPng(dir / "alpha.png").rgba, translucent.rgba);
  fs::remove_all(dir);
}

TEST(PngFrameWriterTest, AFrameThatCannotBeWrittenIsReportedByFinish) {
  PngFrameWriter writer(2, 1);
  writer.Write(fs::temp_directory_path() / "sideswipe_no_such_folder" / "f.png", Pattern(0));
  EXPECT_THROW(writer.Finish(), core::InputError);
}

}  // namespace
}  // namespace sideswipe::render
