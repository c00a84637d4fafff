// Projective constraints on mapped states (MechanicalSystem::rebuildDofMap):
// a point fixed on a state that selection mappings copy (Identity, Subset,
// SubsetMulti, and chains of them) fixes the independent point it copies.
// Each scene is checked against the same constraint written on the
// independent state.

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

// A falling strip of four points tied by springs; {CONSTRAINED} holds the
// constraint, on the strip itself or on a mapped copy.
std::string strip(const std::string& constrained) {
    return R"(
<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0  3 0 0"/>
  <UniformMass vertexMass="0.1"/>
  <SpringForceField spring="0 1 200 0 1  1 2 200 0 1  2 3 200 0 1"/>
)" + constrained +
           "</Node>\n";
}

std::vector<Vec3> afterSteps(const std::string& xml, int steps) {
    auto sim = test::makeSimulation(xml);
    for (int s = 0; s < steps; ++s)
        sim->step();
    return test::componentAt<MechanicalState>(*sim, "/root/dofs").centers();
}

void expectSame(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(a[i], b[i]) << "point " << i;
}

TEST(ConstraintsOnMappedStates, FixedThroughIdentityIsFixedOnTheInput) {
    const auto direct = afterSteps(strip(R"(<FixedProjectiveConstraint indices="0 3"/>)"), 10);
    const auto mapped = afterSteps(strip(R"(
  <Node name="copy"><MechanicalObject/><IdentityMapping/><FixedProjectiveConstraint indices="0 3"/></Node>)"),
                                   10);
    expectSame(mapped, direct);
    EXPECT_EQ(mapped[0], Vec3(0, 0, 0));
    EXPECT_EQ(mapped[3], Vec3(3, 0, 0));
    EXPECT_LT(mapped[1].z(), -1e-4) << "the free points fell";
}

TEST(ConstraintsOnMappedStates, FixedThroughASubsetChainNamesThePointsItCopies) {
    // Subset point 1 is strip point 3; the identity copy passes it on.
    const auto direct = afterSteps(strip(R"(<FixedProjectiveConstraint indices="3"/>)"), 10);
    const auto mapped = afterSteps(strip(R"(
  <Node name="ends"><MechanicalObject/><SubsetMapping indices="0 3"/>
    <Node name="copy"><MechanicalObject/><IdentityMapping/><FixedProjectiveConstraint indices="1"/></Node>
  </Node>)"),
                                   10);
    expectSame(mapped, direct);
}

TEST(ConstraintsOnMappedStates, PartialFixedThroughSubsetMultiMapping) {
    const std::string second = R"(
  <Node name="other"><MechanicalObject name="dofs" position="0 2 0  1 2 0"/><UniformMass vertexMass="0.1"/>
    <SpringForceField spring="0 1 100 0 1"/></Node>)";
    const auto run = [&](const std::string& constraint, const std::string& path) {
        auto sim = test::makeSimulation(strip(second + constraint));
        for (int s = 0; s < 10; ++s)
            sim->step();
        return test::componentAt<MechanicalState>(*sim, path).centers();
    };
    const std::string direct = R"(
  <PartialFixedProjectiveConstraint indices="2" fixedDirections="0 0 1"/>
  <Node name="o"><PartialFixedProjectiveConstraint mstate="@/root/other/dofs" indices="1" fixedDirections="0 0 1"/></Node>)";
    const std::string mapped = R"(
  <Node name="joined"><MechanicalObject/>
    <SubsetMultiMapping input="@/root/dofs @/root/other/dofs" indexPairs="0 2  1 1"/>
    <PartialFixedProjectiveConstraint indices="0 1" fixedDirections="0 0 1"/>
  </Node>)";
    expectSame(run(mapped, "/root/dofs"), run(direct, "/root/dofs"));
    expectSame(run(mapped, "/root/other/dofs"), run(direct, "/root/other/dofs"));
    EXPECT_EQ(run(mapped, "/root/other/dofs")[1].z(), 0.0);
}

} // namespace
} // namespace flexgraph
