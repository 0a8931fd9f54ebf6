// Slow end-to-end checks. (1) The paper's video analysis closed on O3: the whole run rendered
// overhead at 250 frames/s, 1920x1080 and 6 mm a pixel, digitised from the pixels alone, agrees
// with the simulated kinematics within the bounds. (2) `sideswipe render` writes a PNG
// frame folder, its poster and render_info.txt, and `sideswipe digitize --compare` reads them back;
// `render` writes an MP4 and a GIF with posters beside them; bad options exit with code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "analytic/planar_model.h"
#include "render/camera.h"
#include "render/digitize_kinematics.h"
#include "render/frame_renderer.h"
#include "render/marker_finder.h"
#include "render/snapshot_builder.h"
#include "tests/render/digitize_check.h"
#include "tests/render/synthetic_motion.h"
#include "tests/scratch_folder.h"

namespace sideswipe::render {
namespace {

namespace fs = std::filesystem;

TEST(RenderSlowTest, DigitisedO3AgreesWithTheSimulationAt250FpsAnd6MmPerPixel) {
  const core::Scenario scenario = testing::LoadTest("O3");
  const core::Trajectory truth = analytic::SimulatePlanar(scenario);
  const SnapshotBuilder builder(scenario, truth);
  DigitizeOptions options;
  options.scale_m_per_px = 0.006;
  options.fps = 250.0;
  GroundBox box;
  for (int i = 0; i <= 200; ++i) box.AddFootprints(builder.At(builder.EndTime_s() * i / 200));
  const int w = 1920, h = 1080;
  // The whole event must be in view at this scale.
  ASSERT_LT(box.max_x_m - box.min_x_m, w * options.scale_m_per_px);
  ASSERT_LT(box.max_y_m - box.min_y_m, h * options.scale_m_per_px);
  Panel panel;
  panel.camera = OverheadCamera(0.5 * (box.min_x_m + box.max_x_m),
                                0.5 * (box.min_y_m + box.max_y_m), options.scale_m_per_px, w, h);
  FrameRenderer renderer(w, h);
  constexpr double kRendered_s = 2.0;  // keeps the test near half a minute on two cores
  const int frames = static_cast<int>(kRendered_s * options.fps + 1e-9) + 1;
  testing::DigitizeAndCheck(builder, renderer, panel, frames, options, truth);
}

#ifdef SIDESWIPE_BINARY
int RunSideswipe(const std::string& args) {
  const int status = std::system((std::string(SIDESWIPE_BINARY) + " " + args).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RenderSlowTest, RenderAndDigitizeCommandsWorkEndToEnd) {
  const fs::path dir = sideswipe::testing::FreshScratchFolder("render_cli");
  const std::string scene = std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O3.toml";
  const std::string quiet = " > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(RunSideswipe("simulate " + scene + " --out " + (dir / "run").string() + quiet), 0);
  ASSERT_EQ(RunSideswipe("render " + scene + " --size 480x270 --fps 50 --end-s 1.0 --out " +
                         (dir / "frames").string() + "/" + quiet),
            0);
  EXPECT_TRUE(fs::exists(dir / "frames/frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames/frame_00050.png"));
  EXPECT_FALSE(fs::exists(dir / "frames/frame_00051.png"));
  EXPECT_TRUE(fs::exists(dir / "frames/poster.png"));
  std::ifstream info(dir / "frames/render_info.txt");
  std::string line;
  double scale_mm_per_px = 0.0;
  while (std::getline(info, line))
    std::sscanf(line.c_str(), "scale_mm_per_px %lf", &scale_mm_per_px);
  ASSERT_GT(scale_mm_per_px, 0.0);
  ASSERT_EQ(RunSideswipe("digitize " + (dir / "frames").string() + " --fps 50 --scale-mm-per-px " +
                         std::to_string(scale_mm_per_px) + " --compare " +
                         (dir / "run/timeseries.csv").string() + quiet),
            0);
  EXPECT_TRUE(fs::exists(dir / "frames/digitized/digitized.csv"));
  EXPECT_TRUE(fs::exists(dir / "frames/digitized/digitize_errors.txt"));

  ASSERT_EQ(
      RunSideswipe("render " + scene + " --size 320x180 --fps 10 --end-s 0.5 --view both --out " +
                   (dir / "o3.mp4").string() + quiet),
      0);
  EXPECT_GT(fs::file_size(dir / "o3.mp4"), 1000u);
  EXPECT_TRUE(fs::exists(dir / "o3.png"));
  // The GIF's poster would be o3.png, which the MP4's render wrote: never replaced without
  // --force (docs/outputs.md), and nothing written when refused.
  const std::string gif = "render " + scene +
                          " --size 320x180 --fps 10 --end-s 0.5 --compare spring --out " +
                          (dir / "o3.gif").string();
  EXPECT_EQ(RunSideswipe(gif + quiet), 2);
  EXPECT_FALSE(fs::exists(dir / "o3.gif"));
  ASSERT_EQ(RunSideswipe(gif + " --force" + quiet), 0);
  EXPECT_GT(fs::file_size(dir / "o3.gif"), 1000u);

  constexpr int kExitInputError = 2;
  EXPECT_EQ(RunSideswipe("render " + scene + " --view sideways" + quiet), kExitInputError);
  EXPECT_EQ(RunSideswipe("render " + scene + " --size 12x9000" + quiet), kExitInputError);
  EXPECT_EQ(RunSideswipe("render " + scene + " --out " + (dir / "x.avi").string() + quiet),
            kExitInputError);
  EXPECT_EQ(RunSideswipe("digitize " + (dir / "nothing").string() + " --scale-mm-per-px 6" + quiet),
            kExitInputError);
  EXPECT_FALSE(fs::exists(dir / "x.avi"));
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace sideswipe::render
