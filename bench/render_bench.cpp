// Renderer benchmarks: frames a second of O3 at 1280x720 with encoding excluded (draw, resolve and
// read back; target >= 150 frames/s, and a drawn 4x frame at most 1.5 times an empty one), the
// same for scene geometry alone and without parts of the scene, the presentation view at 1920x1080
// and 1280x720 with 1, 2 or 4 samples, PNG frames (one file, and a
// folder through the writer threads; target >= 60 frames/s) and the wall time of a 1.5 s event
// rendered to MP4 at 60 frames/s through ffmpeg (target <= 10 s). Frame benchmarks also report
// the process's CPU time (llvmpipe's threads included), steadier than wall time on a loaded
// machine.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"
#include "render/camera.h"
#include "render/follow_camera.h"
#include "render/frame_renderer.h"
#include "render/png_frame_writer.h"
#include "render/png_io.h"
#include "render/run_media.h"
#include "render/scene_geometry.h"
#include "render/snapshot_builder.h"
#include "render/video_writer.h"

namespace {

using namespace sideswipe;

const core::Scenario& O3() {
  static const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"));
  return scenario;
}

const core::Trajectory& O3Run() {
  static const core::Trajectory trajectory = models::Run(O3(), models::ModelKind::kSpring);
  return trajectory;
}

render::Panel O3Panel(const render::SnapshotBuilder& builder, double t_s, int w, int h) {
  render::GroundBox box;
  for (int i = 0; i <= 20; ++i) box.AddFootprints(builder.At(1.5 * i / 20));
  render::Panel panel;
  panel.camera = render::FitOverheadCamera(box, w, h);
  panel.frame = builder.At(t_s);
  return panel;
}

void BM_RenderFrame1280x720(benchmark::State& state) {
  const render::SnapshotBuilder builder(O3(), O3Run());
  render::RendererOptions options;
  options.samples = static_cast<int>(state.range(0));
  render::FrameRenderer renderer(1280, 720, options);
  render::Image image;
  int k = 0;
  for (auto _ : state) {
    renderer.Render({O3Panel(builder, (k++ % 90) / 60.0, 1280, 720)}, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame1280x720)
    ->ArgName("samples")
    ->Arg(4)
    ->Arg(2)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// Where the drawn 4x frame's time goes (docs/rendering.md "Speed"): range(0) 0 draws the O3
/// frame without its 1 m grid, 1 without its HUD, 2 the bodies alone (neither).
void BM_RenderFrameParts1280x720(benchmark::State& state) {
  const render::SnapshotBuilder builder(O3(), O3Run());
  render::RendererOptions options;
  const int part = static_cast<int>(state.range(0));
  if (part != 1) options.style.grid_half_extent_m = 0.0;
  render::FrameRenderer renderer(1280, 720, options);
  render::Image image;
  int k = 0;
  for (auto _ : state) {
    render::Panel panel = O3Panel(builder, (k++ % 90) / 60.0, 1280, 720);
    panel.hud = part == 0;
    renderer.Render({panel}, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_RenderFrameParts1280x720)
    ->ArgName("part")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_SceneGeometry(benchmark::State& state) {
  const render::SnapshotBuilder builder(O3(), O3Run());
  const render::Panel panel = O3Panel(builder, 0.7, 1280, 720);
  render::TriangleBatch batch;
  for (auto _ : state) {
    batch.clear();
    render::BuildSceneGeometry(panel.frame, panel.camera, render::SceneStyle{}, batch);
    benchmark::DoNotOptimize(batch.vertices().data());
  }
}
BENCHMARK(BM_SceneGeometry)->Unit(benchmark::kMicrosecond);

void BM_Mp4Of1p5sAt60fps(benchmark::State& state) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "sideswipe_bench.mp4";
  for (auto _ : state) {
    // What `sideswipe render --fps 60 --end-s 1.5` does: snapshots, frames, ffmpeg (libx264).
    const render::SnapshotBuilder builder(O3(), O3Run());
    render::FrameRenderer renderer(1280, 720);
    render::VideoWriter video(out, 1280, 720, 60.0);
    render::Image image;
    for (int k = 0; k <= 90; ++k) {
      renderer.Render({O3Panel(builder, k / 60.0, 1280, 720)}, image);
      video.Write(image);
    }
    video.Finish();
  }
  std::filesystem::remove(out);
}
BENCHMARK(BM_Mp4Of1p5sAt60fps)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

namespace {
void BM_EmptyFrame1280x720(benchmark::State& state) {
  sideswipe::render::RendererOptions options;
  options.samples = static_cast<int>(state.range(0));
  sideswipe::render::FrameRenderer renderer(1280, 720, options);
  sideswipe::render::Image image;
  for (auto _ : state) renderer.Render({}, image);
}
BENCHMARK(BM_EmptyFrame1280x720)
    ->Arg(4)
    ->Arg(2)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
}  // namespace

namespace {
using namespace sideswipe;

/// 30 rendered O3 frames at 1280x720 (overhead, 4x), for the PNG benchmarks.
const std::vector<render::Image>& O3Frames() {
  static const std::vector<render::Image> frames = [] {
    const render::SnapshotBuilder builder(O3(), O3Run());
    render::FrameRenderer renderer(1280, 720);
    std::vector<render::Image> out;
    for (int k = 0; k < 30; ++k)
      out.push_back(renderer.Render({O3Panel(builder, k / 20.0, 1280, 720)}));
    return out;
  }();
  return frames;
}

/// One PNG frame written by one thread at zlib level `range(0)`.
void BM_WritePng1280x720(benchmark::State& state) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "sideswipe_bench.png";
  const auto& frames = O3Frames();
  std::size_t k = 0, bytes = 0;
  for (auto _ : state) {
    render::WritePng(out, frames[k++ % frames.size()], static_cast<int>(state.range(0)));
    bytes = std::filesystem::file_size(out);
  }
  std::filesystem::remove(out);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["kB_per_frame"] = bytes / 1000.0;
}
BENCHMARK(BM_WritePng1280x720)
    ->ArgName("level")
    ->Arg(1)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// A folder of 30 PNG frames through the writer's `range(0)` threads at level 1, as
/// `sideswipe render --out DIR/` writes them (drawing excluded).
void BM_PngFolder1280x720(benchmark::State& state) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "sideswipe_bench_frames";
  std::filesystem::create_directories(dir);
  const auto& frames = O3Frames();
  for (auto _ : state) {
    render::PngFrameWriter writer(static_cast<int>(state.range(0)), 1);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      writer.Write(dir / ("frame_" + std::to_string(k) + ".png"), frames[k]);
    }
    writer.Finish();
  }
  std::filesystem::remove_all(dir);
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * frames.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PngFolder1280x720)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The presentation view of O3 (draw, resolve, read back) at range(0) x range(0) * 9 / 16 pixels
/// with range(1) samples per pixel, its insets drawn when range(2) is 1 (presentation_insets.h):
/// the settings docs/rendering.md "Speed" compares for video.
void BM_PresentationFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = w * 9 / 16;
  const render::SnapshotBuilder builder(O3(), O3Run());
  const render::FollowCamera camera(builder, builder.EndTime_s());
  render::RendererOptions options;
  options.samples = static_cast<int>(state.range(1));
  options.presentation.insets.damage = state.range(2) != 0;
  render::FrameRenderer renderer(w, h, options);
  render::Image image;
  int k = 0;
  for (auto _ : state) {
    const double t_s = (k++ % 90) / 60.0;
    render::Panel panel;
    panel.camera = camera.At(t_s, w, h);
    panel.frame = builder.At(t_s);
    renderer.Render({panel}, image);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PresentationFrame)
    ->ArgNames({"width", "samples", "insets"})
    ->Args({1920, 4, 1})
    ->Args({1920, 4, 0})
    ->Args({1920, 2, 1})
    ->Args({1920, 1, 1})
    ->Args({1280, 4, 1})
    ->Args({1280, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
}  // namespace
