// Renderer benchmarks: frames a second of O3 at 1280x720 with encoding excluded (draw, resolve and
// read back; target >= 150 frames/s), the same for scene geometry alone, and the wall time of a
// 1.5 s event rendered to MP4 at 60 frames/s through ffmpeg (target <= 10 s).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"
#include "render/camera.h"
#include "render/frame_renderer.h"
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
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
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
    ->UseRealTime();
}  // namespace
