// Time per step of SOFA's Lagrangian route (framework/lagrangian,
// docs/contact.md, "Lagrangian contact"):
//
//   RigidCubes/N   N rigid 10 cm cubes of 1 kg (8 mapped corners each, one
//                  UncoupledConstraintCorrection per cube, one ODE solver for
//                  all), dropped 2 cm onto a static floor side by side; 40
//                  steps of 10 ms from the start, through the impacts and the
//                  resting contact (mu = 0.5, BlockGaussSeidelConstraintSolver)
//   RigidCubesUnbuilt/N  the same under UnbuiltGaussSeidelConstraintSolver:
//                  the same sweeps from the compliance's columns, W never
//                  formed (ComplianceOperator.h)
//   RestingPlate/S, RestingPlateUnbuilt/S  a rigid 1 kg plate on S x S
//                  mapped points 1 cm apart (one UncoupledConstraintCorrection,
//                  n = 6), resting at the contact distance on the floor: 3 S^2
//                  rows, 20 steps; W formed (m^2) against unbuilt (6 m)
//   SlidingBlock   the incline test's deformable cube (8 nodes, exact
//                  LinearSolverConstraintCorrection) sliding on a 30 degree
//                  floor, mu = 0.3, solved to 1e-13: 50 steps
//
// Loading and init are not timed; ms/step is the steps' wall time over their
// number, rows the constraint rows of the last step.
//
//     bench_lagrangian [benchmark flags]
//
// Results and machine: docs/performance.md.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <benchmark/benchmark.h>

#include "components/BuiltinComponents.h"
#include "framework/io/ResultReporter.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/AnimationLoop.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;

namespace {

const std::string floor = R"(
  <Node name="floor">
    <MechanicalObject position="-2 -2 0  2 -2 0  2 2 0  -2 2 0"/>
    <MeshTopology triangles="0 1 2  0 2 3"/>
    <TriangleCollisionModel moving="false" simulated="false"/>
  </Node>)";

std::string header(const std::string& gravity, double mu, const std::string& tolerance,
                   const std::string& solver = "BlockGaussSeidelConstraintSolver") {
    return R"(<Node name="root" dt="0.01" gravity=")" + gravity + R"(">
  <FreeMotionAnimationLoop/>
  <)" + solver +
           R"( maxIterations="5000" tolerance=")" + tolerance + R"("/>
  <CollisionPipeline/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.01" contactDistance="0.001"/>
  <CollisionResponse response="FrictionContactConstraint" responseParams="mu=)" +
           std::to_string(mu) + R"("/>)" + floor;
}

std::string rigidCubes(int count, const std::string& solver = "BlockGaussSeidelConstraintSolver") {
    std::string xml = header("0 0 -9.81", 0.5, "1e-8", solver) + R"(
  <Node name="cubes">
    <EulerImplicitSolver/> <SparseLDLSolver/>)";
    for (int k = 0; k < count; ++k) {
        const double x = 0.15 * (k % 4) - 0.225, y = 0.15 * (k / 4);
        xml += R"(
    <Node name="cube)" +
               std::to_string(k) + R"(">
      <MechanicalObject template="Rigid3" position=")" +
               std::to_string(x) + " " + std::to_string(y) + R"( 0.071  0 0 0 1"/>
      <UniformMass vertexMass="1 1 0.0016667 0 0 0 0.0016667 0 0 0 0.0016667"/>
      <UncoupledConstraintCorrection/>
      <Node name="corners">
        <MechanicalObject position="-0.05 -0.05 -0.05  0.05 -0.05 -0.05  -0.05 0.05 -0.05  0.05 0.05 -0.05
          -0.05 -0.05 0.05  0.05 -0.05 0.05  -0.05 0.05 0.05  0.05 0.05 0.05"/>
        <PointCollisionModel/>
        <RigidMapping/>
      </Node>
    </Node>)";
    }
    return xml + "\n  </Node>\n</Node>";
}

std::string slidingBlock() {
    const double pi = std::acos(-1.0);
    const std::string gravity =
        std::to_string(9.81 * std::sin(pi / 6)) + " 0 " + std::to_string(-9.81 * std::cos(pi / 6));
    return header(gravity, 0.3, "1e-13") + R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="2 2 2" min="-0.05 -0.05 0.001" max="0.05 0.05 0.101"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <UniformMass vertexMass="0.125"/>
    <TetrahedronFEMForceField youngModulus="1e7" poissonRatio="0.3" topology="@tets"/>
    <PointCollisionModel/>
    <LinearSolverConstraintCorrection/>
  </Node>
</Node>)";
}

std::string restingPlate(int side, const std::string& solver) {
    const double a = 0.01 * side;
    std::string points;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            points += std::to_string(0.01 * (i - 0.5 * (side - 1))) + " " +
                      std::to_string(0.01 * (j - 0.5 * (side - 1))) + " 0 ";
    const std::string ixx = std::to_string(a * a / 12), izz = std::to_string(a * a / 6);
    return header("0 0 -9.81", 0.5, "1e-8", solver) + R"(
  <Node name="plate">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject template="Rigid3" position="0 0 0.001  0 0 0 1"/>
    <UniformMass vertexMass="1 1 )" +
           ixx + " 0 0 0 " + ixx + " 0 0 0 " + izz + R"("/>
    <UncoupledConstraintCorrection/>
    <Node name="points">
      <MechanicalObject position=")" +
           points + R"("/>
      <PointCollisionModel/>
      <RigidMapping/>
    </Node>
  </Node>
</Node>)";
}

void runSteps(benchmark::State& state, const std::string& xml, int steps) {
    double stepping = 0, rows = 0;
    for (auto _ : state) {
        state.PauseTiming();
        fg::Diagnostics notices;
        fg::Simulation sim(fg::loadSceneFromText(xml, "bench.xml", notices));
        sim.init();
        state.ResumeTiming();
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k)
            sim.step();
        stepping += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto* loop = dynamic_cast<const fg::ResultReporter*>(sim.compiled().animationLoop);
        rows = loop->result()["constraintRows"].get<double>();
    }
    state.counters["ms/step"] = 1e3 * stepping / (static_cast<double>(state.iterations()) * steps);
    state.counters["rows"] = rows;
}

void RigidCubes(benchmark::State& state) {
    runSteps(state, rigidCubes(static_cast<int>(state.range(0))), 40);
}

void RigidCubesUnbuilt(benchmark::State& state) {
    runSteps(state, rigidCubes(static_cast<int>(state.range(0)), "UnbuiltGaussSeidelConstraintSolver"), 40);
}

void RestingPlate(benchmark::State& state) {
    runSteps(state, restingPlate(static_cast<int>(state.range(0)), "BlockGaussSeidelConstraintSolver"), 20);
}

void RestingPlateUnbuilt(benchmark::State& state) {
    runSteps(state, restingPlate(static_cast<int>(state.range(0)), "UnbuiltGaussSeidelConstraintSolver"), 20);
}

void SlidingBlock(benchmark::State& state) {
    runSteps(state, slidingBlock(), 50);
}

BENCHMARK(RigidCubes)->Arg(4)->Arg(16)->Arg(48)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(RigidCubesUnbuilt)->Arg(16)->Arg(48)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(RestingPlate)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(RestingPlateUnbuilt)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(SlidingBlock)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    if (fg::builtinComponentCount() == 0) { // links the component library's registrations
        std::fprintf(stderr, "bench_lagrangian: built-in components are not registered\n");
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
