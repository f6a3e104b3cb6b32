// The synthetic Carmine's cost per frame on the paper cell at 640x480 (CAMERA): render +
// read-back, the sensor model alone, and the whole camera (render + sensor model; and through
// sim::SimCamera, which also gathers the world's visual bodies). Numbers in
// docs/performance.md "## Camera". Run: build/benchmarks/render_bench
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "cell_views.h"
#include "render/renderer.h"
#include "render/sensor_model.h"

namespace kittwin::render {
namespace {

// llvmpipe page-faults every frame when glibc trims the heap (engineering notes): as main.cc.
// Setting M_TRIM_THRESHOLD also turns off glibc's dynamic mmap threshold, so every image-sized
// buffer (> 128 KiB) is a fresh mmap that page-faults: M_MMAP_THRESHOLD is raised too, unless
// KITTWIN_BENCH_TRIM_ONLY=1 (what src/app/main.cc does today).
const int kTrim = [] {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const char* only = std::getenv("KITTWIN_BENCH_TRIM_ONLY");
  if (!(only && std::string(only) == "1")) mallopt(M_MMAP_THRESHOLD, 1 << 30);
  return 0;
}();

const testing::CellView& View(const std::string& name) {
  static std::map<std::string, std::unique_ptr<testing::CellView>> views;
  auto& v = views[name];
  if (!v) v = testing::MakeCellView(testing::CellPath(), name);
  return *v;
}

Renderer& SharedRenderer() {
  static Renderer r;
  return r;
}

void Counters(benchmark::State& state, const testing::CellView& v) {
  state.counters["triangles"] = v.triangles;
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderAndReadBack(benchmark::State& state, const char* view, bool colour) {
  const auto& v = View(view);
  Renderer& r = SharedRenderer();
  for (auto _ : state) {
    RenderedView out = r.Render(v.meshes, v.X_WC, v.scene.camera.K, colour);
    benchmark::DoNotOptimize(out.depth_m.data());
  }
  Counters(state, v);
}
BENCHMARK_CAPTURE(BM_RenderAndReadBack, parts_overview, "parts_overview", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderAndReadBack, parts_overview_depth_only, "parts_overview", false)
    ->Unit(benchmark::kMillisecond);

void BM_SensorModel(benchmark::State& state, const char* view, bool noise) {
  const auto& v = View(view);
  const RenderedView rendered = SharedRenderer().Render(v.meshes, v.X_WC, v.scene.camera.K);
  SensorSpec spec;
  spec.noise = noise;
  const SensorModel model(spec);
  Rng rng(1);
  for (auto _ : state) {
    DepthFrame f = model.Apply(rendered, rng);
    benchmark::DoNotOptimize(f.depth_mm.data());
  }
  Counters(state, v);
}
BENCHMARK_CAPTURE(BM_SensorModel, parts_overview_noise_on, "parts_overview", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SensorModel, parts_overview_noise_off, "parts_overview", false)
    ->Unit(benchmark::kMillisecond);

void BM_SensorStages(benchmark::State& state, int stage) {
  const auto& v = View("parts_overview");
  const RenderedView rendered = SharedRenderer().Render(v.meshes, v.X_WC, v.scene.camera.K);
  for (auto _ : state) {
    if (stage == 0) benchmark::DoNotOptimize(ProjectorShadowMask(rendered, 0.075).data());
    if (stage == 1) benchmark::DoNotOptimize(SurfaceCosines(rendered).data());
  }
}
BENCHMARK_CAPTURE(BM_SensorStages, shadows, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SensorStages, cosines, 1)->Unit(benchmark::kMillisecond);

void BM_CameraFrame(benchmark::State& state, const char* view) {
  const auto& v = View(view);
  const SensorModel model;
  Rng rng(2);
  for (auto _ : state) {
    DepthFrame f = CaptureCarmine(SharedRenderer(), model, v.meshes, v.X_WC, v.scene.camera.K, rng);
    benchmark::DoNotOptimize(f.depth_mm.data());
  }
  Counters(state, v);
}
BENCHMARK_CAPTURE(BM_CameraFrame, parts_overview, "parts_overview")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CameraFrame, box_overview, "box_overview")->Unit(benchmark::kMillisecond);

void BM_SimCameraCapture(benchmark::State& state, const char* view) {
  const auto& v = View(view);
  sim::SimCamera cam(*v.placement.world, v.scene.camera, Rng(3));
  for (auto _ : state) {
    DepthFrame f = cam.Capture();
    benchmark::DoNotOptimize(f.depth_mm.data());
  }
  Counters(state, v);
}
BENCHMARK_CAPTURE(BM_SimCameraCapture, parts_overview, "parts_overview")
    ->Unit(benchmark::kMillisecond);

void BM_ContextCreation(benchmark::State& state) {
  for (auto _ : state) {
    Renderer r;
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_ContextCreation)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace kittwin::render
