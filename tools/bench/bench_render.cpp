// Off-screen snapshot frames of the paper's tetrahedral ring (issue 6:
// "Frame time at 1280x720 for the 3072-tet ring, aiming at no more than
// 50 ms per frame after warm-up").
//
// The scene is scenes/paper/oring_fem_pull.xml (1088 nodes, 3072 tetrahedra,
// 2048 boundary triangles drawn by OglModel; two hands and their grasp
// points), run for its one static step; every frame is 1280 x 720 px from the
// scene's camera, after one warm-up frame (llvmpipe compiles the shaders):
//
// The scene's OglModel colours the ring by strain energy density and draws a
// colour bar; "plain" is the same scene with a uniform colour (the last
// argument of Gather and Frame: 0 plain, 1 coloured).
//
//   Gather                      the visual models' geometry at the state
//   Render/<supersample>/<msaa> drawing + downsampling (the Renderer alone)
//   RenderNoGround/<msaa>       the Renderer without the ground plane
//   ColorBar                    the colour bar alone, painted into a 1280 x 720 image
//   EncodePng                   libpng, to memory
//   Frame/<supersample>/<msaa>  all three: what one snapshot costs
//
//     bench_render [benchmark flags]
//
// Results and machine: docs/performance.md.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "components/BuiltinComponents.h"
#include "framework/io/SceneLoader.h"
#include "framework/render/ColorBar.h"
#include "framework/render/Renderer.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/render/VisualModel.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;

namespace {

struct Scene {
    std::unique_ptr<fg::Simulation> sim;
    std::unique_ptr<fg::SnapshotRecorder> recorder; ///< for gatherScene()
};

struct Bench {
    Scene plain, colored;
    fg::SnapshotRecorder* recorder = nullptr; ///< the coloured scene's
    fg::CameraView view;
    const Scene& scene(std::int64_t colored) const { return colored != 0 ? this->colored : plain; }
};

Bench* bench = nullptr;

/// The scene after its static step; `plain`: its OglModel in one colour, without the colour map and bar.
Scene loadRing(bool plain) {
    const std::filesystem::path file =
        std::filesystem::path(FLEXGRAPH_SOURCE_DIR) / "scenes" / "paper" / "oring_fem_pull.xml";
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    if (plain) {
        const std::size_t start = xml.find("<OglModel"), end = xml.find("/>", start);
        if (start == std::string::npos || end == std::string::npos)
            throw std::runtime_error("no OglModel in " + file.string());
        xml.replace(start, end + 2 - start, R"(<OglModel name="surface" color="0.2 0.45 0.85"/>)");
    }
    Scene s;
    fg::Diagnostics notices;
    s.sim = std::make_unique<fg::Simulation>(fg::loadSceneFromText(xml, file.string(), notices));
    s.sim->init();
    s.sim->step();
    const std::filesystem::path unused = std::filesystem::temp_directory_path() / "flexgraph_bench_render";
    s.recorder = std::make_unique<fg::SnapshotRecorder>(*s.sim, unused.string(), fg::SnapshotSchedule{}, 1);
    return s;
}

std::unique_ptr<Bench> buildBench() {
    if (fg::builtinComponentCount() == 0)
        throw std::runtime_error("built-in components are not registered");
    auto b = std::make_unique<Bench>();
    b->plain = loadRing(true);
    b->colored = loadRing(false);
    b->recorder = b->colored.recorder.get();
    b->view = b->colored.sim->compiled().cameras.front()->view();
    b->view.width = 1280;
    b->view.height = 720;
    std::size_t triangles = 0;
    const fg::RenderScene scene = b->recorder->gatherScene();
    for (const fg::SurfaceMesh& m : scene.meshes)
        triangles += m.triangleCount();
    std::fprintf(stderr, "setup: %zu triangles drawn, %zu colour bar(s)\n", triangles, scene.colorBars.size());
    return b;
}

void BM_Gather(benchmark::State& state) {
    const fg::SnapshotRecorder& recorder = *bench->scene(state.range(0)).recorder;
    for (auto _ : state)
        benchmark::DoNotOptimize(recorder.gatherScene());
}

void BM_Render(benchmark::State& state) {
    fg::Renderer renderer(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    const fg::RenderScene scene = bench->recorder->gatherScene();
    (void)renderer.render(scene, bench->view); // warm-up: shader compilation
    for (auto _ : state)
        benchmark::DoNotOptimize(renderer.render(scene, bench->view));
}

/// The same without the ground plane, which covers most of the frame: the cost of shading it.
void BM_RenderNoGround(benchmark::State& state) {
    fg::Renderer renderer(1, static_cast<int>(state.range(0)));
    fg::RenderScene scene = bench->recorder->gatherScene();
    scene.ground = false;
    (void)renderer.render(scene, bench->view);
    for (auto _ : state)
        benchmark::DoNotOptimize(renderer.render(scene, bench->view));
}

void BM_ColorBar(benchmark::State& state) {
    const std::vector<fg::ColorBar> bars = bench->recorder->gatherScene().colorBars;
    fg::ColorBarPainter painter;
    fg::Image image{1280, 720, std::vector<std::uint8_t>(3 * 1280 * 720, 255)};
    for (auto _ : state) {
        painter.paint(image, bars);
        benchmark::DoNotOptimize(image.rgb.data());
    }
}

void BM_EncodePng(benchmark::State& state) {
    fg::Renderer renderer(2);
    const fg::Image image = renderer.render(bench->recorder->gatherScene(), bench->view);
    for (auto _ : state)
        benchmark::DoNotOptimize(fg::encodePng(image));
}

void BM_Frame(benchmark::State& state) {
    fg::Renderer renderer(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    const fg::SnapshotRecorder& recorder = *bench->scene(state.range(2)).recorder;
    (void)renderer.render(recorder.gatherScene(), bench->view);
    for (auto _ : state)
        benchmark::DoNotOptimize(fg::encodePng(renderer.render(recorder.gatherScene(), bench->view)));
}

BENCHMARK(BM_Gather)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({1, 4})
    ->Args({2, 1})
    ->Args({2, 4})
    ->Args({3, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_RenderNoGround)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_ColorBar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Frame)
    ->Args({1, 1, 0})
    ->Args({1, 1, 1})
    ->Args({1, 4, 0})
    ->Args({1, 4, 1})
    ->Args({2, 4, 1})
    ->Args({3, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    auto b = buildBench();
    bench = b.get();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
