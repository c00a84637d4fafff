// MuJoCo's discipline: once a simulation is warmed up, a time step allocates
// no memory. Global operator new is counted while steps run.

#include <gtest/gtest.h>

#include "support/AllocationCounter.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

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
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

// SparseLDLSolver is not listed: Eigen's SimplicialLDLT copies the permuted
// matrix, and its work arrays beyond 128 KiB, on every factorisation.
INSTANTIATE_TEST_SUITE_P(LinearSolvers, NoAllocation, ::testing::Values("CholmodSolver", "CGLinearSolver"));

// PCGLinearSolver with each preconditioner (the tag's text closes the PCG and
// opens the preconditioner); the factor is refreshed every second solve.
INSTANTIATE_TEST_SUITE_P(
    PCG, NoAllocation,
    ::testing::Values("PCGLinearSolver use_precond=\"false\"",
                      "PCGLinearSolver preconditioner=\"@p\"/><JacobiPreconditioner name=\"p\"",
                      "PCGLinearSolver preconditioner=\"@p\"/><BlockJacobiPreconditioner name=\"p\"",
                      "PCGLinearSolver preconditioner=\"@p\"/><SSORPreconditioner name=\"p\"",
                      "PCGLinearSolver preconditioner=\"@p\" update_step=\"2\"/><CholmodSolver "
                      "name=\"p\""));

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// Contact queries (analytic, Bullet GJK/EPA, Bullet's mesh tree) and the
// friction anchors allocate nothing in a step, even as contacts open and close.
TEST(NoAllocation, ContactWithFriction) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/> <CholmodSolver/>
  <CylinderObstacle name="cylinder" center="0 0 0.05" radius="0.025" height="0.1"/>
  <BoxObstacle name="table" center="0 0 -0.01" halfExtents="0.2 0.2 0.01"/>
  <MeshObstacle name="wall" position="0.1 -1 -1  0.1 1 -1  0.1 0 1" triangles="0 2 1"/>
  <MechanicalObject position="0 0 0.1015  0.0262 0 0.05  0.05 0.05 0.0013  0.0988 0 0.01"
                    velocity="0.1 0 0  0 0.2 0  0.3 0.1 0  0.2 0 0"/>
  <MeshTopology edges="0 1  1 2  2 3"/>
  <UniformMass vertexMass="0.01"/>
  <ObstacleContactForceField obstacles="@cylinder @table @wall" contactRadius="1.55e-3" stiffness="1e4"
                             samplesPerEdge="2" friction="0.4"/>
</Node>)");
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// Mapped states: phi, J^T f, J^T K J, the geometric stiffness and the
// published outputs use the compiled space and a per-thread workspace, sized
// on the first step: later steps allocate nothing.
TEST(NoAllocation, MappedStates) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver rayleighMass="0.1"/> <CholmodSolver/>
  <Node name="body">
    <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1"/>
    <UniformMass vertexMass="1 1 [0.1 0 0,0 0.1 0,0 0 0.1]"/>
    <Node name="corners">
      <MechanicalObject position="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
      <RigidMapping/>
      <RestShapeSpringsForceField stiffness="50"/>
      <MeshTopology tetrahedra="0 1 2 3"/>
      <Node name="inner">
        <MechanicalObject position="0.02 0.02 0.02  0.01 0.05 0.01"/>
        <BarycentricMapping/>
        <UniformMass vertexMass="0.2"/>
      </Node>
    </Node>
  </Node>
</Node>)");
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// The explicit solver: forces, damping, the lumped division, and, with a
// consistent mass, the linear solver (the factor is kept while M holds).
TEST(NoAllocation, ExplicitEuler) {
    for (const char* mass :
         {"<UniformMass vertexMass=\"0.1\"/>", "<MeshMatrixMass massDensity=\"100\"/> <CholmodSolver/>"}) {
        auto sim = test::makeSimulation(std::string(R"(<Node name="root" gravity="0 0 -9.81" dt="0.001">
  <EulerExplicitSolver/>
  <MechanicalObject position="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
  <MeshTopology tetrahedra="0 1 2 3"/>
  )") + mass + R"(
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 100 0.5 0.1  1 2 100 0.5 0.14  2 3 100 0.5 0.14"/>
</Node>)");
        EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0) << mass;
    }
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// The explicit solver's other paths: a rigid body's inertia block (a
// Cholesky on the stack), a prescribed movement (slaves put on their path),
// a tilted fixed plane (slaves of their own point) and a plane contact with
// damping.
TEST(NoAllocation, ExplicitEulerBlocksAndConstraints) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81" dt="0.001">
  <EulerExplicitSolver/>
  <Node name="body">
    <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0.3826834 0.9238795" velocity="0 0 0 1 0 2"/>
    <UniformMass vertexMass="2 1 [0.3 0 0,0 0.1 0,0 0 0.2]"/>
  </Node>
  <Node name="points">
    <MechanicalObject position="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
    <UniformMass vertexMass="0.1"/>
    <LinearMovementProjectiveConstraint indices="0" keyTimes="0 1" movements="0 0 0  0 0 0.2"/>
    <FixedPlaneProjectiveConstraint direction="1 1 0" indices="2"/>
    <PlaneForceField normal="0 0 1" d="0.05" stiffness="100" damping="2"/>
    <SpringForceField spring="0 1 100 0.5 0.1  1 2 100 0.5 0.14  2 3 100 0.5 0.14"/>
  </Node>
</Node>)");
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

// A cloth: the membrane (both methods), the bending springs of all four kinds
// and Volino's bending, on a 3 x 3 sheet held at two corners.
TEST(NoAllocation, ClothMembraneAndBending) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver rayleighMass="0.1"/> <CholmodSolver/>
  <RegularGridTopology name="grid" n="4 4 1" min="0 0 0" max="0.3 0.3 0"/>
  <MechanicalObject/>
  <DiagonalMass massDensity="0.2"/>
  <TriangularFEMForceField youngModulus="60" poissonRatio="0.3"/>
  <TriangleFEMForceField method="small" youngModulus="600" poissonRatio="0.3" thickness="0.01"/>
  <TriangularBendingSprings stiffness="3" damping="0.1"/>
  <QuadularBendingSprings stiffness="3" damping="0.1"/>
  <FastTriangularBendingSprings bendingStiffness="0.01"/>
  <TriangleBendingSprings stiffness="3" damping="0.1"/>
  <QuadBendingSprings stiffness="3" damping="0.1"/>
  <FixedProjectiveConstraint indices="0 3"/>
</Node>)");
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

// BTDLinearSolver on a chain of beams: its blocks are sized at the first
// factorisation.
TEST(NoAllocation, BlockTridiagonalBeams) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0">
  <EulerImplicitSolver rayleighMass="0.1"/> <BTDLinearSolver/>
  <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1  3 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1 1 2 2 3"/>
  <FixedProjectiveConstraint indices="0"/>
  <UniformMass vertexMass="1 1 0.01 0 0 0 0.1 0 0 0 0.1"/>
  <BeamFEMForceField radius="0.1" youngModulus="2e7" poissonRatio="0.49"/>
</Node>)");
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

} // namespace
} // namespace flexgraph
