// Mappings (framework/mechanics/MappedSpace.h):
//   BM_BarycentricApply     x_out = phi(x_in) for 10,000 points embedded in a
//                           3,000-tetrahedron mesh, per call
//   BM_BarycentricApplyJT   f_in += J^T f_out for the same points, per call
//   BM_SpringsIteration/direct, /mapped
//                           one Newton iteration's evaluation (forces, stiffness
//                           assembled) of a spring lattice on independent DOFs,
//                           and of the same springs on an IdentityMapping of them:
//                           the overhead of the mapping
// Results and how to run: docs/performance.md.

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "components/BuiltinComponents.h"
#include "framework/io/SceneLoader.h"
#include "framework/linalg/SparseAssembler.h"
#include "framework/mechanics/MechanicalSystem.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;

namespace {

/// A box of nx x ny x nz cubes, 6 tetrahedra each, and `points` pseudo-random
/// points inside it (a fixed linear congruential sequence).
std::string embeddedScene(int nx, int ny, int nz, int points) {
    std::ostringstream xml;
    xml << "<Node name=\"root\"><StaticSolver/><SparseLDLSolver/>"
        << "<RegularGridTopology name=\"grid\" n=\"" << nx + 1 << ' ' << ny + 1 << ' ' << nz + 1
        << "\" min=\"0 0 0\" max=\"" << nx << ' ' << ny << ' ' << nz << "\"/>"
        << "<Node name=\"tets\"><TetrahedronSetTopologyContainer name=\"container\"/>"
        << "<Hexa2TetraTopologicalMapping input=\"@../grid\" output=\"@container\"/>"
        << "<MechanicalObject name=\"dofs\" position=\"@../grid.position\"/>"
        << "<Node name=\"visual\"><MechanicalObject name=\"points\" position=\"";
    unsigned long long s = 12345;
    const auto next = [&] {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) / 9007199254740992.0;
    };
    for (int i = 0; i < points; ++i)
        xml << next() * nx << ' ' << next() * ny << ' ' << next() * nz << ' ';
    xml << "\"/><BarycentricMapping/></Node></Node></Node>";
    return xml.str();
}

/// A lattice of n^3 points with springs along the edges of its cubes, on the
/// independent state or on an IdentityMapping of it (the same springs, from
/// a MeshTopology of the grid's edges in a child node, either way).
std::string latticeScene(int n, bool mapped) {
    std::ostringstream xml;
    xml << "<Node name=\"root\" gravity=\"0 0 0\"><StaticSolver/><SparseLDLSolver/>"
        << "<RegularGridTopology name=\"grid\" n=\"" << n << ' ' << n << ' ' << n << "\" min=\"0 0 0\" max=\"" << n - 1
        << ' ' << n - 1 << ' ' << n - 1 << "\"/><MechanicalObject name=\"dofs\"/>";
    if (mapped)
        xml << "<Node name=\"mapped\"><MechanicalObject name=\"copy\"/><IdentityMapping/>"
            << "<MeshTopology edges=\"@../grid.edges\"/><MeshSpringForceField stiffness=\"100\"/></Node>";
    else
        xml << "<Node name=\"springs\"><MeshTopology edges=\"@../grid.edges\"/>"
            << "<MeshSpringForceField stiffness=\"100\"/></Node>";
    xml << "</Node>";
    return xml.str();
}

std::unique_ptr<fg::Simulation> load(const std::string& xml, const char* name) {
    if (fg::builtinComponentCount() == 0)
        throw std::runtime_error("built-in components are not registered");
    fg::Diagnostics notices;
    auto sim = std::make_unique<fg::Simulation>(fg::loadSceneFromText(xml, name, notices));
    sim->init();
    return sim;
}

struct Embedded {
    std::unique_ptr<fg::Simulation> sim;
    const fg::MechanicalSystem* system = nullptr;
    fg::Configuration q;
};

Embedded& embedded() {
    static Embedded e = [] {
        Embedded b;
        b.sim = load(embeddedScene(10, 10, 5, 10000), "embedded.xml");
        b.system = b.sim->compiled().systems.front().get();
        fg::DofVector v;
        b.system->gather(b.q, v);
        const fg::MappedSpace& space = b.system->mappedSpace();
        std::fprintf(stderr, "embedded: %d independent DOFs, %zu mappings, %d mapped points\n", b.system->dofCount(),
                     space.mappings().size(), space.mappings().front()->output().mappedSize());
        return b;
    }();
    return e;
}

void BM_BarycentricApply(benchmark::State& state) {
    Embedded& b = embedded();
    const fg::MappedSpace& space = b.system->mappedSpace();
    fg::MappedSpace::Workspace& ws = space.workspace();
    for (auto _ : state) {
        space.extend(b.q, space.allMappings(), ws);
        benchmark::DoNotOptimize(ws.q.q.data());
    }
    state.counters["points"] = space.mappings().front()->output().mappedSize();
}

void BM_BarycentricApplyJT(benchmark::State& state) {
    Embedded& b = embedded();
    const fg::MappedSpace& space = b.system->mappedSpace();
    fg::MappedSpace::Workspace& ws = space.workspace();
    space.extend(b.q, space.allMappings(), ws);
    const fg::StateLayout& out = space.mappings().front()->outputLayout();
    for (auto _ : state) {
        state.PauseTiming();
        space.clearForces(space.allMappings(), ws);
        ws.f.segment(out.dofOffset, 3 * out.size).setConstant(1.0);
        state.ResumeTiming();
        space.pullBack(space.allMappings(), ws);
        benchmark::DoNotOptimize(ws.f.data());
    }
    state.counters["points"] = out.size;
}

void BM_SpringsIteration(benchmark::State& state) {
    const bool mapped = state.range(0) != 0;
    auto sim = load(latticeScene(16, mapped), "lattice.xml");
    const fg::MechanicalSystem& system = *sim->compiled().systems.front();
    fg::Configuration q;
    fg::DofVector v;
    system.gather(q, v);
    for (std::size_t i = 0; i < q.q.size(); ++i) // off rest, so the springs pull
        q.q[i] *= 1.0 + 0.01 * static_cast<double>(i % 7);
    fg::DofVector f = fg::DofVector::Zero(system.dofCount());
    fg::SparseAssembler k;
    k.configure(system.dofMap());
    for (auto _ : state) {
        f.setZero();
        k.begin();
        system.addForceAndStiffness(q, f, k, 1.0);
        k.finish();
        benchmark::DoNotOptimize(k.matrix().valuePtr());
    }
    state.counters["dofs"] = system.dofCount();
    state.SetLabel(mapped ? "springs on an IdentityMapping" : "springs on the independent state");
}

} // namespace

BENCHMARK(BM_BarycentricApply)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BarycentricApplyJT)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpringsIteration)->Arg(0)->Arg(1)->ArgName("mapped")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
