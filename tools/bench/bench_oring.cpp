// Steps per second of the paper's Section III success scene
// (scenes/paper/oring_beam_success.xml: the 40-node beam ring, two grasps,
// two 3e10 N/m hands, friction contact with the cylinder; dt = 10 ms, 450
// steps = 4.5 s), from load to the last step. The paper ran "almost real
// time"; the aim here is at least 100x real time.
//
//   OringSuccess/physics   the scene without its VTKExporter and with no
//                          output folder: simulation cost only
//   OringSuccess/outputs   the scene as shipped, writing its VTK frames every
//                          10 steps and the force log into a temporary folder
//
// Counters: steps/s and simulated seconds per wall second (x real time).
// Before timing, one run must report the scene's success criterion as met.
//
//     bench_oring [benchmark flags]
//
// Results and machine: docs/performance.md.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "components/BuiltinComponents.h"
#include "framework/io/RunSummary.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;
namespace fs = std::filesystem;

namespace {

constexpr int steps = 450;
constexpr double simulatedSeconds = 4.5;

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    if (!in)
        throw std::runtime_error("cannot read " + p.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& p, const std::string& text) {
    std::ofstream out(p);
    if (!(out << text))
        throw std::runtime_error("cannot write " + p.string());
}

/// A copy of the success scene and its world in `folder`, without the
/// VTKExporter when `exporter` is false.
fs::path sceneCopy(const fs::path& folder, bool exporter) {
    const fs::path paper = fs::path(FLEXGRAPH_SOURCE_DIR) / "scenes" / "paper";
    std::string world = readText(paper / "oring_beam_world.xml");
    if (!exporter) {
        const auto begin = world.find("<VTKExporter");
        if (begin == std::string::npos)
            throw std::runtime_error("the world scene has no VTKExporter to remove");
        world.erase(begin, world.find("/>", begin) + 2 - begin);
    }
    fs::create_directories(folder);
    writeText(folder / "oring_beam_world.xml", world);
    writeText(folder / "oring_beam_success.xml", readText(paper / "oring_beam_success.xml"));
    return folder / "oring_beam_success.xml";
}

std::unique_ptr<fg::Simulation> runScene(const fs::path& scene, const std::string& outputFolder) {
    fg::Diagnostics notices;
    auto sim = std::make_unique<fg::Simulation>(fg::loadScene(scene.string(), notices));
    sim->setOutputDirectory(outputFolder);
    sim->init();
    for (int k = 0; k < steps; ++k)
        sim->step();
    sim->finish();
    return sim;
}

void BM_OringSuccess(benchmark::State& state, bool outputs) {
    const fs::path folder = fs::temp_directory_path() / ("flexgraph-bench-oring-" + std::to_string(outputs));
    const fs::path scene = sceneCopy(folder, outputs);
    const std::string outputFolder = outputs ? (folder / "out").string() : "";
    if (outputs)
        fs::create_directories(outputFolder);
    {
        // The scene must still do its job.
        auto sim = runScene(scene, outputFolder);
        const auto summary = nlohmann::json::parse(fg::runSummaryJson(*sim, {scene.string(), 0.0}));
        if (!summary.value("success", false)) {
            state.SkipWithError("the success scene did not seat the ring");
            return;
        }
    }
    for (auto _ : state) {
        auto sim = runScene(scene, outputFolder);
        benchmark::DoNotOptimize(sim.get());
    }
    state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["x_real_time"] = benchmark::Counter(simulatedSeconds, benchmark::Counter::kIsIterationInvariantRate);
    fs::remove_all(folder);
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    if (fg::builtinComponentCount() == 0) {
        std::fprintf(stderr, "bench_oring: built-in components are not registered\n");
        return 1;
    }
    for (const bool outputs : {false, true})
        benchmark::RegisterBenchmark(outputs ? "OringSuccess/outputs" : "OringSuccess/physics", BM_OringSuccess,
                                     outputs)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->Repetitions(5)
            ->ReportAggregatesOnly(true);
    try {
        benchmark::RunSpecifiedBenchmarks();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_oring: %s\n", e.what());
        return 1;
    }
    benchmark::Shutdown();
    return 0;
}
