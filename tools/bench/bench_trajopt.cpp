// The TrajectoryOptimizer on the paper's Section IV scene,
// scenes/paper/oring_tetra_plan.xml (1088 nodes, 3072 tetrahedra, mixed u/p,
// cylinder; issue 5 "Benchmarks"):
//
//   Plan/threads:N                the whole plan at T = 10 (set-up, quasi-static
//                                 start, every continuation stage)
//   NewtonIteration/T/threads     one Newton iteration at the start iterate: the
//                                 T samples' assembly, factorisations and Schur
//                                 complements, the block-tridiagonal hand
//                                 solve, the back-substitution and one
//                                 line-search trial (T = 5 .. 80; 1 and 2 threads)
//
//     bench_trajopt [benchmark flags]
//
// Results and machine: docs/performance.md.

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>

#include "components/BuiltinComponents.h"
#include "components/planner/TrajectoryOptimizer.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;

namespace {

/// The plan scene; its file name resolves its include (oring_tetra_world.xml).
const std::filesystem::path planScene =
    std::filesystem::path(FLEXGRAPH_SOURCE_DIR) / "scenes" / "paper" / "oring_tetra_plan.xml";

std::string sceneText(int samples, int threads) {
    const std::filesystem::path& file = planScene;
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    const auto replace = [&text](const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        if (at == std::string::npos)
            throw std::runtime_error("oring_tetra_plan.xml has no " + from);
        text.replace(at, from.size(), to);
    };
    replace("nbSamples=\"10\"", "nbSamples=\"" + std::to_string(samples) + "\"");
    replace("threads=\"2\"", "threads=\"" + std::to_string(threads) + "\"");
    return text;
}

struct Loaded {
    std::unique_ptr<fg::Simulation> sim;
    fg::TrajectoryOptimizer* planner = nullptr;
};

Loaded load(int samples, int threads) {
    if (fg::builtinComponentCount() == 0)
        throw std::runtime_error("built-in components are not registered");
    fg::Diagnostics notices;
    Loaded l;
    l.sim = std::make_unique<fg::Simulation>(
        fg::loadSceneFromText(sceneText(samples, threads), planScene.string(), notices));
    l.sim->init();
    for (const auto& c : l.sim->root().components())
        if (auto* p = dynamic_cast<fg::TrajectoryOptimizer*>(c.get()))
            l.planner = p;
    if (l.planner == nullptr)
        throw std::runtime_error("no TrajectoryOptimizer in the root node");
    return l;
}

void Plan(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        state.PauseTiming();
        Loaded l = load(10, threads);
        state.ResumeTiming();
        const fg::PlanResult r = l.planner->plan(const_cast<fg::CompiledScene&>(l.sim->compiled()));
        if (!r.converged)
            state.SkipWithError(r.failure.c_str());
        state.counters["newtonIterations"] = r.report["iterations"].get<double>();
    }
}

void NewtonIteration(benchmark::State& state) {
    const int samples = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
    Loaded l = load(samples, threads);
    fg::TrajectoryOptimizer& p = *l.planner;
    p.setUp(const_cast<fg::CompiledScene&>(l.sim->compiled()));
    p.setPenaltyFraction(1e-3);
    std::string failure;
    if (!p.initialise(failure)) {
        state.SkipWithError(failure.c_str());
        return;
    }
    fg::trajopt::Step step;
    for (auto _ : state) {
        p.assembleAll();
        if (!p.newtonStep(1e-6, step)) {
            state.SkipWithError("the Newton step failed");
            break;
        }
        benchmark::DoNotOptimize(p.valueAlong(step, 1.0));
    }
    state.counters["samples"] = samples;
}

BENCHMARK(Plan)->Arg(1)->Arg(2)->Iterations(1)->Repetitions(3)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(NewtonIteration)
    ->ArgsProduct({{5, 10, 20, 40, 80}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
