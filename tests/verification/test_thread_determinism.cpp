// Deterministic multithreaded assembly: the element force fields evaluate
// their elements on the WorkerPool and sum in element order
// (OrderedElementLoop.h), so energy, forces and the assembled Hessian, and
// a whole simulation, are bit-identical for 1, 2, 3 and 4 threads, and a
// warmed-up step with worker threads allocates nothing.

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/WorkerPool.h"
#include "framework/linalg/SparseAssembler.h"

#include "support/AllocationCounter.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

struct PoolThreads {
    explicit PoolThreads(unsigned threads) { WorkerPool::shared().setThreadCount(threads); }
    ~PoolThreads() { WorkerPool::shared().setThreadCount(1); }
};

/// A bar of 4 x 4 x 14 nodes (1 755 tetrahedra or 351 hexahedra: several
/// blocks of the ordered loop) under gravity, clamped at z = 0, with FORCEFIELD.
std::string barScene(const std::string& forceField, bool tetrahedra) {
    std::string xml = R"(<Node name="root" dt="0.01" gravity="0 -9.81 0">
  <EulerImplicitSolver/>
  <CholmodSolver/>
  <RegularGridTopology name="grid" min="0 0 0" max="0.06 0.06 0.26" n="4 4 14"/>
  <MechanicalObject name="state"/>
  TOPOLOGY
  MASS
  FORCEFIELD
  <BoxROI name="clamp" box="-0.001 -0.001 -0.001 0.061 0.061 0.0001"/>
  <FixedProjectiveConstraint indices="@clamp.indices"/>
</Node>)";
    const auto put = [&](const std::string& key, const std::string& text) {
        xml.replace(xml.find(key), key.size(), text);
    };
    put("TOPOLOGY", tetrahedra ? R"(<TetrahedronSetTopologyContainer name="tetras"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>)"
                               : "");
    put("MASS",
        tetrahedra ? R"(<DiagonalMass massDensity="1000" topology="@tetras"/>)" : R"(<UniformMass totalMass="1.2"/>)");
    put("FORCEFIELD", forceField);
    return xml;
}

struct Evaluation {
    double energy = 0;
    std::vector<double> force;
    std::vector<double> hessian; ///< the assembled lower triangle's values
};

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

/// Energy, force and Hessian at a deformed configuration (every coordinate
/// moved by a smooth field), with `threads` worker threads.
Evaluation evaluate(const std::string& xml, unsigned threads) {
    PoolThreads pool(threads);
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    for (std::size_t i = 0; i < q.q.size(); ++i)
        q.q[i] += 2e-3 * std::sin(0.37 * static_cast<double>(i));
    Evaluation out;
    DofVector f = DofVector::Zero(system.dofCount());
    out.energy = system.energyAndForce(q, f);
    DofVector f2 = DofVector::Zero(system.dofCount());
    SparseAssembler K;
    K.configure(system.dofMap());
    K.begin();
    system.addForceAndStiffness(q, f2, K, 1.0);
    K.finish();
    out.force.assign(f.data(), f.data() + f.size());
    out.hessian.assign(K.matrix().valuePtr(), K.matrix().valuePtr() + K.matrix().nonZeros());
    // The combined evaluation adds the same forces as the force-only one.
    EXPECT_TRUE(sameBits(out.force, std::vector<double>(f2.data(), f2.data() + f2.size())));
    return out;
}

class ThreadDeterminism : public ::testing::TestWithParam<std::pair<const char*, bool>> {};

TEST_P(ThreadDeterminism, EnergyForceAndHessianAreBitIdentical) {
    const std::string xml = barScene(GetParam().first, GetParam().second);
    const Evaluation one = evaluate(xml, 1);
    ASSERT_TRUE(std::isfinite(one.energy));
    ASSERT_GT(one.hessian.size(), 1000u);
    for (unsigned threads : {2u, 3u, 4u}) {
        const Evaluation many = evaluate(xml, threads);
        EXPECT_EQ(std::memcmp(&one.energy, &many.energy, sizeof(double)), 0) << threads << " threads";
        EXPECT_TRUE(sameBits(one.force, many.force)) << threads << " threads";
        EXPECT_TRUE(sameBits(one.hessian, many.hessian)) << threads << " threads";
    }
}

INSTANTIATE_TEST_SUITE_P(
    ElementForceFields, ThreadDeterminism,
    ::testing::Values(
        std::pair{R"(<TetrahedronFEMForceField method="large" youngModulus="2e6" poissonRatio="0.45"/>)", true},
        std::pair{R"(<TetrahedronFEMForceField method="small" youngModulus="2e6" poissonRatio="0.45"/>)", true},
        std::pair{R"(<TetrahedronFEMForceField method="svd" youngModulus="2e6" poissonRatio="0.45"/>)", true},
        std::pair{
            R"(<TetrahedronHyperelasticityFEMForceField topology="@tetras" materialName="MooneyRivlin" ParameterSet="2e5 5e4 1e7"/>)",
            true},
        std::pair{R"(<HexahedronFEMForceField method="polar" youngModulus="2e6" poissonRatio="0.45"/>)", false},
        std::pair{
            R"(<CorotationalFEMForceField template="Vec3,Tetrahedron" youngModulus="2e6" poissonRatio="0.45" topology="@tetras"/>)",
            true},
        std::pair{R"(<CorotationalFEMForceField template="Vec3,Hexahedron" youngModulus="2e6" poissonRatio="0.45"/>)",
                  false}));

/// The final positions and velocities after `steps` steps with `threads` threads.
std::vector<double> finalState(const std::string& xml, unsigned threads, int steps) {
    PoolThreads pool(threads);
    auto sim = test::makeSimulation(xml);
    for (int k = 0; k < steps; ++k)
        sim->step();
    Configuration q;
    DofVector v;
    test::firstSystem(*sim).gather(q, v);
    std::vector<double> state = q.q;
    state.insert(state.end(), v.data(), v.data() + v.size());
    return state;
}

TEST(ThreadDeterminism, ASimulationIsBitIdentical) {
    const std::string xml =
        barScene(R"(<TetrahedronFEMForceField method="large" youngModulus="2e6" poissonRatio="0.45"/>)", true);
    const std::vector<double> one = finalState(xml, 1, 8);
    for (unsigned threads : {2u, 3u})
        EXPECT_TRUE(sameBits(one, finalState(xml, threads, 8))) << threads << " threads";
}

TEST(ThreadDeterminism, AStepWithWorkerThreadsAllocatesNothing) {
    if (!test::countsAllocations())
        GTEST_SKIP() << "no allocation count under ThreadSanitizer (the release and asan runs check it)";
    PoolThreads pool(2);
    auto sim = test::makeSimulation(
        barScene(R"(<TetrahedronFEMForceField method="large" youngModulus="2e6" poissonRatio="0.45"/>)", true));
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 5), 0);
}

} // namespace
} // namespace flexgraph
