// The corotational beam force field alone, on the paper's 40-node ring
// (BeamFEMForceField, Rigid3 frames; E = 4.1 MPa, cross-section radius
// 1.55 mm), hanging from one frame under gravity for 50 steps of 10 ms so
// that every element is bent and twisted. Per evaluation:
//
//   Beam/energy, Beam/force, Beam/energyAndForce
//   Beam/stiffnessBlocks        element blocks handed to an accumulator that
//                               keeps one number: the element cost alone
//   Beam/stiffnessAssembled     replayed into a SparseAssembler's known pattern
//   Beam/forceAndStiffness      the one-pass force and assembled stiffness
//
//     bench_beam [benchmark flags]
//
// Results and machine: docs/performance.md.

#include <cstdio>
#include <memory>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "components/BuiltinComponents.h"
#include "framework/io/SceneLoader.h"
#include "framework/linalg/SparseAssembler.h"
#include "framework/mechanics/MechanicalSystem.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;

namespace {

const char* const hangingRing = R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.01"/> <SparseLDLSolver/>
  <RingGenerator name="ring" radius="0.02605" nbNodes="40" axis="0 1 0"/>
  <MechanicalObject template="Rigid3d" name="frames" position="@ring.position"/>
  <MeshTopology lines="@ring.lines"/>
  <BeamFEMForceField name="beam" youngModulus="4.1e6" poissonRatio="0.45" radius="1.55e-3"/>
  <BeamMass massDensity="1100"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>)";

struct Bench {
    std::unique_ptr<fg::Simulation> sim;
    fg::MechanicalSystem* system = nullptr;
    const fg::ForceField* beam = nullptr;
    fg::Configuration q; ///< the hanging, deformed ring
};

Bench* bench = nullptr;

std::unique_ptr<Bench> buildBench() {
    if (fg::builtinComponentCount() == 0)
        throw std::runtime_error("built-in components are not registered");
    auto b = std::make_unique<Bench>();
    fg::Diagnostics notices;
    b->sim = std::make_unique<fg::Simulation>(fg::loadSceneFromText(hangingRing, "hanging_ring.xml", notices));
    b->sim->init();
    for (int i = 0; i < 50; ++i)
        b->sim->step();
    b->system = b->sim->compiled().systems.front().get();
    for (const fg::ForceField* ff : b->system->forceFields)
        if (ff->name() == "beam")
            b->beam = ff;
    if (b->beam == nullptr)
        throw std::runtime_error("the scene has no force field named 'beam'");
    fg::DofVector v;
    b->system->gather(b->q, v);
    return b;
}

/// Keeps one number per block: what the element costs, without assembly.
struct Discard final : fg::MatrixAccumulator {
    double sum = 0;
    void add(int, int, double v) override { sum += v; }
    void addBlock(int, int, const fg::Mat3& b) override { sum += b(0, 0); }
};

void BM_Energy(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(bench->beam->energy(bench->q));
}

void BM_Force(benchmark::State& state) {
    fg::DofVector f = fg::DofVector::Zero(bench->system->dofCount());
    for (auto _ : state) {
        f.setZero();
        bench->beam->addForce(bench->q, f);
        benchmark::DoNotOptimize(f.data());
    }
}

void BM_EnergyAndForce(benchmark::State& state) {
    fg::DofVector f = fg::DofVector::Zero(bench->system->dofCount());
    for (auto _ : state) {
        f.setZero();
        benchmark::DoNotOptimize(bench->beam->energyAndForce(bench->q, f));
    }
}

void BM_StiffnessBlocks(benchmark::State& state) {
    Discard discard;
    for (auto _ : state) {
        bench->beam->addStiffness(bench->q, discard, 1.0);
        benchmark::DoNotOptimize(discard.sum);
    }
}

void BM_StiffnessAssembled(benchmark::State& state) {
    fg::SparseAssembler k;
    k.configure(bench->system->dofMap());
    for (auto _ : state) {
        k.begin();
        bench->beam->addStiffness(bench->q, k, 1.0);
        k.finish();
        benchmark::DoNotOptimize(k.matrix().valuePtr());
    }
}

void BM_ForceAndStiffness(benchmark::State& state) {
    fg::SparseAssembler k;
    k.configure(bench->system->dofMap());
    fg::DofVector f = fg::DofVector::Zero(bench->system->dofCount());
    for (auto _ : state) {
        f.setZero();
        k.begin();
        bench->beam->addForceAndStiffness(bench->q, f, k, 1.0);
        k.finish();
        benchmark::DoNotOptimize(k.matrix().valuePtr());
    }
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const std::unique_ptr<Bench> built = buildBench();
    bench = built.get();
    benchmark::RegisterBenchmark("Beam/energy", BM_Energy)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("Beam/force", BM_Force)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("Beam/energyAndForce", BM_EnergyAndForce)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("Beam/stiffnessBlocks", BM_StiffnessBlocks)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("Beam/stiffnessAssembled", BM_StiffnessAssembled)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("Beam/forceAndStiffness", BM_ForceAndStiffness)->Unit(benchmark::kMicrosecond);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
