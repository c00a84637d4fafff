// The clamped bar of issue 15, made SOFA's way: a RegularGridTopology of
// nx x ny x nz nodes (0.1 x 0.1 x 0.38 m) split into tetrahedra by
// Hexa2TetraTopologicalMapping (6 per hexahedron), TetrahedronFEMForceField
// method="large", E = 2 MPa, nu = 0.45, DiagonalMass of 1000 kg/m^3,
// gravity, the end z = 0 fixed (BoxROI + FixedProjectiveConstraint), and a
// dynamic EulerImplicitSolver with dt = 10 ms.
//
//   Bar/<nodes>/<solver>/<newton>/threads:<n>
//     nodes   6x6x20 (2 850 tetrahedra), 12x12x44 (31 218), 20x20x80 (171 114)
//     solver  cholmod: CholmodSolver (supernodal, OpenBLAS on one thread)
//             cg:      CGLinearSolver, Jacobi, |r|/|b| < 1e-8, at most 2000 iterations
//     newton  one:       one Newton iteration per step, accepted (SOFA's one
//                        linearisation per step: NewtonRaphsonSolver
//                        maxNbIterationsNewton=1 acceptAtIterationLimit=true),
//                        from the extrapolated guess
//             linearized (SofaBenchmarkBar only): the same iteration from q0
//                        (newtonGuess="current"): SOFA's linearised step,
//                        whose K(q0) the Rayleigh damping shares
//             converged: Newton to flexgraph's default tolerances
//     threads the WorkerPool's threads (the numbers do not depend on them)
//
//   SofaBenchmarkBar/<newton>/threads:<n>
//     the beam of SOFA's own benchmark suite (alxbilger/SofaBenchmark,
//     TetrahedronFEMForceField.cpp: 5 x 5 x 20 nodes over 10 x 10 x 40,
//     E = 1000, nu = 0.4, DiagonalMass 0.2, Rayleigh 0.1 / 0.1, CG with
//     25 iterations, dt = 10 ms, method large) with
//     FastTetrahedralCorotationalForceField, whose per-step time SOFA
//     published (sofa-framework/sofa pull request 2877: 2.55 to 2.62 ms per
//     frame, on the authors' machine)
//
//   Factorize/<nodes>
//     CHOLMOD's numeric factorisation alone (symbolic analysis reused) of
//     the first step's matrix M/h^2 + K(x0): the yardstick for how a step's
//     time grows with the mesh.
//
// One benchmark iteration is one time step; the scene is loaded, initialised
// and stepped twice (the first factorisation's symbolic analysis) before
// timing. Counters:
//   newton/step   Newton iterations per step
//   peak_MiB      the process's peak resident memory from just before the
//                 scene was loaded to the end of the timed steps (VmHWM,
//                 reset through /proc/self/clear_refs)
//   tetrahedra    the mesh size
//
//     bench_clamped_bar [benchmark flags]
//
// Results and machine: docs/performance.md.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "components/BuiltinComponents.h"
#include "framework/core/WorkerPool.h"
#include "framework/io/RunSummary.h"
#include "framework/io/SceneLoader.h"
#include "framework/linalg/SparseAssembler.h"
#include "framework/simulation/Simulation.h"

#include "BenchSupport.h"

namespace fg = flexgraph;
namespace fs = std::filesystem;

namespace {

struct Grid {
    int nx, ny, nz;
    std::string label() const { return std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz); }
    int tetrahedra() const { return 6 * (nx - 1) * (ny - 1) * (nz - 1); }
};

const char* linearSolverXml(const std::string& solver) {
    if (solver == "cholmod")
        return R"(<CholmodSolver/>)";
    return R"(<CGLinearSolver iterations="2000" tolerance="1e-8" threshold="1e-30"/>)";
}

const char* newtonXml(const std::string& newton) {
    if (newton == "one" || newton == "linearized")
        return R"(<NewtonRaphsonSolver maxNbIterationsNewton="1" acceptAtIterationLimit="true"/>)";
    return "";
}

std::string barScene(const Grid& g, const std::string& solver, const std::string& newton) {
    return R"(<Node name="root" dt="0.01" gravity="0 -9.81 0">
    <DefaultAnimationLoop/>
    <Node name="bar">
        <EulerImplicitSolver/>
        )" +
           std::string(linearSolverXml(solver)) + newtonXml(newton) + R"(
        <RegularGridTopology name="grid" min="0 0 0" max="0.1 0.1 0.38" n=")" +
           std::to_string(g.nx) + " " + std::to_string(g.ny) + " " + std::to_string(g.nz) + R"("/>
        <MechanicalObject template="Vec3d" name="state"/>
        <TetrahedronSetTopologyContainer name="tetras"/>
        <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>
        <DiagonalMass massDensity="1000" topology="@tetras"/>
        <TetrahedronFEMForceField name="FEM" method="large" youngModulus="2e6" poissonRatio="0.45" topology="@tetras"/>
        <BoxROI name="clamp" box="-0.001 -0.001 -0.001 0.101 0.101 0.0001"/>
        <FixedProjectiveConstraint indices="@clamp.indices"/>
    </Node>
</Node>
)";
}

/// SOFA's benchmark beam (see the file comment), written from its parameters.
std::string sofaBenchmarkBar(const std::string& newton) {
    return R"(<Node name="root" dt="0.01" gravity="0 -9 0">
    <DefaultAnimationLoop/>
    <Node name="beam">
        <EulerImplicitSolver rayleighStiffness="0.1" rayleighMass="0.1" newtonGuess=")" +
           std::string(newton == "linearized" ? "current" : "extrapolated") + R"("/>
        <CGLinearSolver iterations="25" tolerance="1e-9" threshold="1e-9"/>
        )" +
           std::string(newtonXml(newton)) +
           R"(
        <RegularGridTopology name="grid" min="-5 -5 0" max="5 5 40" n="5 5 20"/>
        <MechanicalObject template="Vec3d"/>
        <TetrahedronSetTopologyContainer name="tetras"/>
        <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>
        <DiagonalMass massDensity="0.2" topology="@tetras"/>
        <FastTetrahedralCorotationalForceField youngModulus="1000" poissonRatio="0.4" method="large" topology="@tetras"/>
        <BoxROI name="clamp" box="-6 -6 -1 50 6 0.1"/>
        <FixedProjectiveConstraint indices="@clamp.indices"/>
    </Node>
</Node>
)";
}

/// Resets the peak resident set size to the current one (Linux >= 4.0).
void resetPeakMemory() {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
}

/// VmHWM: the peak resident set size since the last reset (MiB).
double peakMemoryMiB() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stod(line.substr(6)) / 1024.0; // kB
    return 0;
}

int newtonIterations(const fg::Simulation& sim) {
    const auto summary = nlohmann::json::parse(fg::runSummaryJson(sim, {"bar", 0.0}));
    return summary.at("newtonIterations").at("total").get<int>();
}

/// Steps the scene `xml` (one step per benchmark iteration) with `threads` threads.
void stepScene(benchmark::State& state, const std::string& xml, const std::string& label, unsigned threads) {
    fg::WorkerPool::shared().setThreadCount(threads);
    const fs::path scene = fs::temp_directory_path() / ("flexgraph-bench-bar-" + label + ".xml");
    {
        std::ofstream out(scene);
        out << xml;
    }
    resetPeakMemory();
    fg::Diagnostics notices;
    auto sim = std::make_unique<fg::Simulation>(fg::loadScene(scene.string(), notices));
    sim->init();
    for (int k = 0; k < 2; ++k)
        sim->step();
    const int newtonBefore = newtonIterations(*sim);
    for (auto _ : state)
        sim->step();
    const double steps = static_cast<double>(state.iterations());
    state.counters["newton/step"] = (newtonIterations(*sim) - newtonBefore) / steps;
    state.counters["peak_MiB"] = peakMemoryMiB();
    sim.reset();
    fs::remove(scene);
    fg::WorkerPool::shared().setThreadCount(1);
}

void BM_Bar(benchmark::State& state, Grid grid, std::string solver, std::string newton, unsigned threads) {
    stepScene(state, barScene(grid, solver, newton), grid.label(), threads);
    state.counters["tetrahedra"] = grid.tetrahedra();
}

void BM_SofaBenchmarkBar(benchmark::State& state, std::string newton, unsigned threads) {
    stepScene(state, sofaBenchmarkBar(newton), "sofa-benchmark", threads);
    state.counters["tetrahedra"] = Grid{5, 5, 20}.tetrahedra();
}

void BM_Factorize(benchmark::State& state, Grid grid) {
    const fs::path scene = fs::temp_directory_path() / ("flexgraph-bench-bar-factor-" + grid.label() + ".xml");
    {
        std::ofstream out(scene);
        out << barScene(grid, "cholmod", "");
    }
    fg::Diagnostics notices;
    auto sim = std::make_unique<fg::Simulation>(fg::loadScene(scene.string(), notices));
    sim->init();
    const fg::MechanicalSystem& system = *sim->compiled().systems.front();
    fg::Configuration q;
    fg::DofVector v;
    system.gather(q, v);
    fg::SparseAssembler H;
    H.configure(system.dofMap());
    H.begin();
    system.addStiffness(q, H, 1.0);
    system.addMassMatrix(q, H, 1.0 / (0.01 * 0.01));
    H.finish();

    fg::Node holders("solvers");
    fg::bench::StandaloneInit ctx;
    fg::LinearSolver& solver = fg::bench::makeLinearSolver(holders, ctx, {"cholmod", "CholmodSolver", {}});
    if (solver.factorize(H.matrix(), H.patternVersion()) != fg::LinearSolver::Status::Ok) {
        state.SkipWithError("the first step's matrix is not positive definite");
        return;
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(solver.factorize(H.matrix(), H.patternVersion()));
    state.counters["dofs"] = static_cast<double>(H.size());
    state.counters["tetrahedra"] = grid.tetrahedra();
    fs::remove(scene);
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    if (fg::builtinComponentCount() == 0) {
        std::fprintf(stderr, "bench_clamped_bar: built-in components are not registered\n");
        return 1;
    }
    for (const char* newton : {"linearized", "one", "converged"})
        for (const unsigned threads : {1u, 2u})
            benchmark::RegisterBenchmark(
                ("SofaBenchmarkBar/" + std::string(newton) + "/threads:" + std::to_string(threads)).c_str(),
                BM_SofaBenchmarkBar, newton, threads)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime()
                ->Iterations(200);
    for (const Grid grid : {Grid{6, 6, 20}, Grid{12, 12, 44}, Grid{20, 20, 80}})
        benchmark::RegisterBenchmark(("Factorize/" + grid.label()).c_str(), BM_Factorize, grid)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    for (const Grid grid : {Grid{6, 6, 20}, Grid{12, 12, 44}, Grid{20, 20, 80}})
        for (const char* solver : {"cholmod", "cg"})
            for (const char* newton : {"one", "converged"})
                for (const unsigned threads : {1u, 2u}) {
                    const std::string name =
                        "Bar/" + grid.label() + "/" + solver + "/" + newton + "/threads:" + std::to_string(threads);
                    // Steps per timing: about a second of work at each size.
                    const int steps = grid.nz <= 20 ? 40 : grid.nz <= 44 ? 8 : 3;
                    benchmark::RegisterBenchmark(name.c_str(), BM_Bar, grid, solver, newton, threads)
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime()
                        ->Iterations(steps);
                }
    try {
        benchmark::RunSpecifiedBenchmarks();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_clamped_bar: %s\n", e.what());
        return 1;
    }
    benchmark::Shutdown();
    return 0;
}
