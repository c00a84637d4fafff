// Every force field of the framework issue against finite differences of its
// own energy (force) and force (stiffness), at perturbed configurations.

#include <gtest/gtest.h>

#include "support/DerivativeChecks.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// Runs the harness on every force field of the scene's first system.
void expectAllForceFieldsConsistent(const std::string& xml, double amplitude, int expectedCount) {
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    ASSERT_EQ(static_cast<int>(system.forceFields.size()), expectedCount);
    for (const ForceField* ff : system.forceFields)
        test::expectDerivativesMatch(*ff, system, q, amplitude);
}

TEST(ForceDerivatives, Vec3ForceFields) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0.3 -9.81 1.2">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0.2  0.5 0.5 1"/>
  <UniformMass totalMass="2.5"/>
  <ConstantForceField indices="1 3" forces="1 2 3  -4 0.5 0"/>
  <RestShapeSpringsForceField points="0 2" stiffness="30 7"/>
  <SpringForceField spring="0 1 100 0 1  1 2 55 0 0.5  2 4 10 0 1.5"/>
  <SpringForceField name="slack" spring="3 4 80 0 0.1" elongationOnly="1"/>
  <MeshTopology tetrahedra="0 1 2 4  0 2 3 4"/>
  <MeshSpringForceField name="mesh" stiffness="12" tetrahedraStiffness="40"/>
</Node>)",
                                   0.05, 6);
}

// SOFA's linear tetrahedra, one per tag, each with another method.
TEST(ForceDerivatives, LinearTetrahedra) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0.1 0.2 1  1 1 1"/>
  <MeshTopology tetrahedra="0 1 2 3  1 4 2 3"/>
  <TetrahedronFEMForceField method="svd" youngModulus="100 300" poissonRatio="0.3"/>
  <TetrahedralCorotationalFEMForceField method="large" youngModulus="200" poissonRatio="0.2 0.45"/>
  <FastTetrahedralCorotationalForceField method="none" youngModulus="50" poissonRatio="0.4"/>
</Node>)",
                                   0.05, 3);
}

TEST(ForceDerivatives, Rigid3ForceFields) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames"
      position="0 0 0 0 0 0 1   1 0 0 0.3826834 0 0 0.9238795   0 2 1 0.5 0.5 0.5 0.5"/>
  <UniformMass vertexMass="2 1 [0.1 0 0,0 0.2 0,0 0 0.3]"/>
  <ConstantForceField force="1 -2 3 0 0 0"/>
  <RestShapeSpringsForceField stiffness="50" angularStiffness="9 4 2"/>
</Node>)",
                                   0.4, 3);
}

// SOFA's 1-D and 2-D points: gravity acts through its first 1 or 2 components.
TEST(ForceDerivatives, Vec1ForceFields) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0.7 -9.81 1.2">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Vec1" name="dofs" position="0  1  2.5  -0.4"/>
  <UniformMass template="Vec1d" totalMass="1.5"/>
  <ConstantForceField template="Vec1" indices="1 2" forces="2  -0.5"/>
  <RestShapeSpringsForceField template="Vec1" points="0 2 3" stiffness="30 7 0.5"/>
  <SpringForceField template="Vec1" spring="0 1 100 0 0.7  1 2 55 0 2  3 2 10 0 1"/>
</Node>)",
                                   0.1, 4);
}

TEST(ForceDerivatives, Vec2ForceFields) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0.7 -9.81 1.2">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Vec2d" name="dofs" position="0 0  1 0  1 1  0.3 -0.2"/>
  <UniformMass vertexMass="0.3"/>
  <ConstantForceField template="Vec2" force="1 -2"/>
  <RestShapeSpringsForceField template="Vec2" stiffness="30"/>
  <SpringForceField spring="0 1 100 0 0.7  1 2 55 0 2"/>
  <MeshTopology triangles="0 1 2  0 2 3"/>
  <MeshSpringForceField name="mesh" template="Vec2" stiffness="12"/>
</Node>)",
                                   0.1, 5);
}

TEST(ForceDerivatives, SpringsBetweenTwoStates) {
    expectAllForceFieldsConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject name="dofs" position="0 0 0  1 0 0"/></Node>
  <Node name="b"><MechanicalObject name="dofs" position="0 1 0  1 1 0.5"/></Node>
  <SpringForceField object1="@a/dofs" object2="@b/dofs" indices1="0 1" indices2="1 0" stiffness="25"/>
</Node>)",
                                   0.1, 1);
}

// Large rotations: the rotational spring far from rest (near pi) still has a
// consistent energy, force and stiffness.
TEST(ForceDerivatives, RigidSpringAtLargeRotation) {
    expectAllForceFieldsConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" rest_position="0 0 0 0 0 0 1"
                    position="0 0 0 0.8660254 0 0.3535534 0.3535534"/>
  <RestShapeSpringsForceField stiffness="5" angularStiffness="3"/>
</Node>)",
                                   0.05, 1);
}

// The beam issue's force fields: the corotational beam on a ring, with its mass.
// (tests/verification/test_beam_derivatives.cpp checks the beam further.)
TEST(ForceDerivatives, BeamForceFields) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <RingGenerator name="ring" radius="0.5" nbNodes="6" axis="0 1 1"/>
  <MechanicalObject template="Rigid3d" position="@ring.position"/>
  <MeshTopology lines="@ring.lines"/>
  <BeamFEMForceField youngModulus="1e4" radius="0.05" shearDeformation="true"/>
  <BeamMass massDensity="1000"/>
</Node>)",
                                   0.1, 2);
}

// Issue 15's membranes and bending force fields on a bent 3 x 3 grid
// (tests/verification/test_membrane.cpp and test_bending_springs.cpp check them further).
TEST(ForceDerivatives, MembraneAndBendingForceFields) {
    expectAllForceFieldsConsistent(R"(
<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="4 4 1" min="0 0 0" max="0.3 0.3 0"/>
  <MechanicalObject/>
  <TriangularFEMForceField youngModulus="60" poissonRatio="0.3"/>
  <TriangleFEMForceField method="small" youngModulus="600" poissonRatio="0.3" thickness="0.01"/>
  <TriangularBendingSprings stiffness="300" damping="1"/>
  <QuadularBendingSprings stiffness="300" damping="1"/>
  <FastTriangularBendingSprings bendingStiffness="2"/>
  <QuadBendingFEMForceField youngModulus="500" poissonRatio="0.3" thickness="0.02"/>
</Node>)",
                                   0.05, 6);
}

} // namespace
} // namespace flexgraph
