// MuJoCo's discipline: once a simulation is warmed up, a time step allocates
// no memory. Global operator new is counted while steps run.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "support/TestScene.h"

// The replacements pair malloc with free by design; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};
} // namespace

void* operator new(std::size_t n) {
    if (counting.load(std::memory_order_relaxed))
        allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n == 0 ? 1 : n))
        return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    return operator new(n);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}

namespace flexgraph {
namespace {

long allocationsDuring(Simulation& sim, int steps) {
    for (int i = 0; i < 5; ++i)
        sim.step(); // warm up: patterns, factorisations, work vectors
    allocations = 0;
    counting = true;
    for (int i = 0; i < steps; ++i)
        sim.step();
    counting = false;
    return allocations.load();
}

const char* const chain = R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.01"/>
  <LINEAR/>
  <MechanicalObject position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0.05"/>
  <UniformMass vertexMass="0.1"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 100 0.1 0.1  1 2 100 0.1 0.1  2 3 100 0.1 0.1"/>
  <RestShapeSpringsForceField points="3" stiffness="5"/>
</Node>)";

class NoAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(NoAllocation, InATimeStep) {
    std::string xml = chain;
    xml.replace(xml.find("<LINEAR/>"), 9, std::string("<") + GetParam() + "/>");
    auto sim = test::makeSimulation(xml);
    EXPECT_EQ(allocationsDuring(*sim, 20), 0);
}

// SparseLDLSolver is not listed: Eigen's SimplicialLDLT copies the permuted
// matrix, and its work arrays beyond 128 KiB, on every factorisation.
INSTANTIATE_TEST_SUITE_P(LinearSolvers, NoAllocation, ::testing::Values("CholmodSolver", "CGLinearSolver"));

} // namespace
} // namespace flexgraph
