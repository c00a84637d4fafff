// Force-controlled hands allocate nothing in a time step: the controller's
// setTime (trajectory evaluation), energy, force and stiffness, for Vec3d and
// Rigid3d hands and every interpolation. Global operator new is counted while
// steps run, as in test_no_allocation.cpp.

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

// The gains are below the paper's 3e10 N/m: at 3e10 the Newton residual has a
// round-off floor of about K ulp(x) (1e-8 to 1e-6 N), some steps miss the
// solver's thresholds and are split, and the solver's failure report
// allocates (see HandController.DISABLED_PaperStiffnessConvergesWithoutSplitting).
const char* const hands = R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver rayleighMass="0.1"/>
  <CholmodSolver/>
  <MechanicalObject name="rope" position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0"/>
  <UniformMass vertexMass="0.1"/>
  <SpringForceField spring="0 1 100 0.1 0.1  1 2 100 0.1 0.1  2 3 100 0.1 0.1"/>
  <Trajectory name="left" times="0 0.05 0.1 0.3" positions="0 0 0  0 0 0.01  0.01 0 0.02  0 0 0.05"
      interpolation="INTERPOLATION"/>
  <HandController trajectory="@left" index="0" label="left" stiffness="3e6"/>
  <Node name="right">
    <MechanicalObject name="frame" template="Rigid3d" position="0.3 0 0 0 0 0 1"/>
    <UniformMass vertexMass="0.2 1 [0.01 0 0,0 0.01 0,0 0 0.01]"/>
    <Trajectory name="path" template="Rigid3d" interpolation="INTERPOLATION" times="0 0.1 0.2"
        positions="0.3 0 0 0 0 0 1  0.3 0 0.02 0 0 0.0998334 0.9950042  0.3 0.01 0.02 0.0998334 0 0 0.9950042"/>
    <HandController template="Rigid3d" trajectory="@path" stiffness="1e6" angularStiffness="50 20 10"/>
  </Node>
</Node>)";

class HandAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(HandAllocation, NoneInATimeStep) {
    std::string xml = hands;
    for (std::size_t at; (at = xml.find("INTERPOLATION")) != std::string::npos;)
        xml.replace(at, 13, GetParam());
    auto sim = test::makeSimulation(xml);
    for (int i = 0; i < 3; ++i)
        sim->step(); // warm up: patterns, factorisations, work vectors
    allocations = 0;
    counting = true;
    for (int i = 0; i < 30; ++i) // through the keyframes and into the hold
        sim->step();
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(Interpolations, HandAllocation, ::testing::Values("linear", "cubic", "minimumJerk"));

} // namespace
} // namespace flexgraph
