// Mappings (framework/mechanics/Mapping.h): force fields and masses on
// mapped states against finite differences with respect to the independent
// DOFs, the barycentric patch test, RigidMapping's geometric stiffness
// (Newton's convergence rate), chains of mappings and masses on mapped states.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "framework/linalg/SparseAssembler.h"
#include "framework/mechanics/MappedForceField.h"
#include "framework/solvers/Objectives.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

struct MappedScene {
    const char* name;
    const char* xml;
    double amplitude;
    int independentDofs;
};

// Each scene puts force fields and a mass on mapped states; the harness
// differentiates them with respect to the independent DOFs only.
const MappedScene mappedScenes[] = {
    {"IdentityVec3", R"(
<Node name="root" gravity="0.3 -9.81 1.2">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0.2"/>
  <Node name="mapped">
    <MechanicalObject name="points"/>
    <IdentityMapping/>
    <UniformMass totalMass="2"/>
    <SpringForceField spring="0 1 100 0 1  1 2 55 0 0.5  0 3 10 0 1.5"/>
    <ConstantForceField indices="1" forces="1 2 3"/>
  </Node>
</Node>)",
     0.1, 12},
    {"SubsetOfPoints", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0.2  0.5 0.5 1"/>
  <Node name="mapped">
    <MechanicalObject name="points"/>
    <SubsetMapping indices="4 1 2"/>
    <SpringForceField spring="0 1 100 0 1  1 2 55 0 0.5  0 2 10 0 1.5"/>
  </Node>
</Node>)",
     0.1, 15},
    {"BarycentricInTetrahedra", R"(
<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1"/>
  <MeshTopology tetrahedra="0 1 2 3  1 2 3 4"/>
  <Node name="surface">
    <MechanicalObject name="points" position="0.1 0.2 0.3  0.6 0.5 0.4  0.2 0.2 0.2  1.2 0.1 -0.1"/>
    <BarycentricMapping/>
    <UniformMass vertexMass="0.3"/>
    <SpringForceField spring="0 1 80 0 0.5  1 2 30 0 0.2  2 3 40 0 1"/>
    <RestShapeSpringsForceField stiffness="20"/>
  </Node>
</Node>)",
     0.05, 15},
    {"BarycentricInAGrid", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology n="3 2 2" min="0 0 0" max="2 1 1"/>
  <MechanicalObject name="dofs"/>
  <Node name="surface">
    <MechanicalObject name="points" position="0.3 0.2 0.7  1.5 0.5 0.5  1.9 0.9 0.1"/>
    <BarycentricMapping/>
    <SpringForceField spring="0 1 80 0 0.5  1 2 30 0 0.2"/>
  </Node>
</Node>)",
     0.05, 36},
    {"BarycentricOnTriangles", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0"/>
  <MeshTopology triangles="0 1 2  0 2 3"/>
  <Node name="points">
    <MechanicalObject position="0.7 0.2 0  0.2 0.6 0  0.5 0.5 0"/>
    <BarycentricMapping/>
    <SpringForceField spring="0 1 80 0 0.5  1 2 30 0 0.2"/>
  </Node>
</Node>)",
     0.05, 12},
    {"RigidToPoints", R"(
<Node name="root" gravity="0 -9.81 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames"
      position="0 0 0 0 0 0 1   1 0 0 0.3826834 0 0 0.9238795"/>
  <Node name="points">
    <MechanicalObject position="0.5 0.2 0  -0.3 0.1 0.4  1.2 0.5 -0.2  1.4 -0.3 0.3"/>
    <RigidMapping rigidIndexPerPoint="0 0 1 1"/>
    <UniformMass vertexMass="0.2"/>
    <SpringForceField spring="0 2 80 0 0.5  1 3 30 0 0.2  0 1 10 0 0.1"/>
    <ConstantForceField indices="1" forces="1 -2 0.5"/>
  </Node>
</Node>)",
     0.3, 12},
    {"RigidToFrames", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="body" position="0 0 0 0 0 0.3826834 0.9238795"/>
  <Node name="frames">
    <MechanicalObject template="Rigid3d" position="1 0 0 0 0 0 1  0 1 0.5 0.5 0.5 0.5 0.5"/>
    <RigidMapping/>
    <RestShapeSpringsForceField stiffness="50" angularStiffness="9"/>
    <ConstantForceField indices="0" forces="1 2 0 0 0 0"/>
  </Node>
</Node>)",
     0.3, 6},
    {"ChainRigidIdentityBarycentric", R"(
<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="body" position="0 0 0 0 0 0 1"/>
  <Node name="corners">
    <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1"/>
    <RigidMapping/>
    <MeshTopology tetrahedra="0 1 2 3"/>
    <Node name="copy">
      <MechanicalObject/>
      <IdentityMapping/>
      <Node name="inner">
        <MechanicalObject position="0.2 0.2 0.2  0.1 0.5 0.1"/>
        <BarycentricMapping/>
        <UniformMass vertexMass="0.5"/>
        <RestShapeSpringsForceField stiffness="80"/>
      </Node>
      <RestShapeSpringsForceField stiffness="10"/>
    </Node>
  </Node>
</Node>)",
     0.3, 6},
    {"SpringBetweenIndependentAndMapped", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <Node name="free"><MechanicalObject name="dofs" position="2 0 0  2 1 0"/></Node>
  <Node name="body">
    <MechanicalObject template="Rigid3d" name="frame" position="0 0 0 0 0 0 1"/>
    <Node name="tip">
      <MechanicalObject name="dofs" position="1 0 0  1 1 0.5"/>
      <RigidMapping/>
    </Node>
  </Node>
  <SpringForceField object1="@free/dofs" object2="@body/tip/dofs" indices1="0 1" indices2="1 0" stiffness="25"/>
</Node>)",
     0.3, 12},
    {"SubsetMultiOfTwoBodies", R"(
<Node name="root" gravity="0 -9.81 0">
  <StaticSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0"/></Node>
  <Node name="b"><MechanicalObject name="dofs" position="3 0 0  3 1 0.5"/></Node>
  <Node name="joined">
    <MechanicalObject name="points"/>
    <SubsetMultiMapping input="@../a/dofs @../b/dofs" indexPairs="0 2  1 0  0 0  1 1"/>
    <UniformMass vertexMass="0.4"/>
    <SpringForceField spring="0 1 80 0 1.5  2 3 30 0 2  0 2 20 0 0.5"/>
  </Node>
</Node>)",
     0.1, 15},
    {"SubsetMultiOfFrameCentresThenRigid", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject template="Rigid3d" name="frame" position="0 0 0 0 0 0 1"/>
    <Node name="tip">
      <MechanicalObject template="Rigid3d" position="1 0 0 0 0 0 1"/>
      <RigidMapping/>
    </Node>
  </Node>
  <Node name="b"><MechanicalObject template="Rigid3d" name="frame" position="2 1 0 0 0.3826834 0 0.9238795"/></Node>
  <Node name="joined">
    <MechanicalObject name="centres"/>
    <SubsetMultiMapping template="Rigid3,Vec3" input="@../a/tip @../b" indexPairs="0 0  1 0"/>
    <SpringForceField spring="0 1 80 0 0.5"/>
    <RestShapeSpringsForceField stiffness="20"/>
  </Node>
</Node>)",
     0.3, 12},
    {"IdentityRigidToCentres", R"(
<Node name="root" gravity="0.3 -9.81 1.2">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames"
      position="0 0 0 0 0 0.3826834 0.9238795  1 0.5 0 0.5 0.5 0.5 0.5"/>
  <Node name="centres">
    <MechanicalObject name="points"/>
    <IdentityMapping template="Rigid3d,Vec3d"/>
    <UniformMass totalMass="2"/>
    <SpringForceField spring="0 1 100 0 0.7"/>
    <RestShapeSpringsForceField stiffness="20"/>
    <ConstantForceField indices="1" forces="1 2 3"/>
  </Node>
</Node>)",
     0.3, 12},
    {"IdentityVec2", R"(
<Node name="root" gravity="0.3 -9.81 1.2">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Vec2" name="dofs" position="0 0  1 0  1 1  0 1.2"/>
  <Node name="mapped">
    <MechanicalObject template="Vec2" name="points"/>
    <IdentityMapping template="Vec2,Vec2"/>
    <UniformMass totalMass="2"/>
    <SpringForceField spring="0 1 100 0 1  1 2 55 0 0.5  0 3 10 0 1.5"/>
    <ConstantForceField indices="1" forces="1 2"/>
  </Node>
</Node>)",
     0.1, 8},
    {"SubsetOfVec1Points", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Vec1" name="dofs" position="0  1  2.5  4"/>
  <Node name="mapped">
    <MechanicalObject template="Vec1" name="points"/>
    <SubsetMapping indices="3 1 2"/>
    <SpringForceField spring="0 1 100 0 1  1 2 55 0 0.5"/>
    <RestShapeSpringsForceField stiffness="7"/>
  </Node>
</Node>)",
     0.1, 4},
    {"DistanceOfPointsWithSpringOnTheElongations", R"(
<Node name="root" gravity="0 -9.81 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0.2"/>
  <EdgeSetTopologyContainer edges="0 1  1 2  2 3  0 2"/>
  <UniformMass vertexMass="0.1"/>
  <Node name="distances">
    <MechanicalObject template="Vec1" name="lengths"/>
    <DistanceMapping template="Vec3,Vec1" restLengths="0.8 1.2 1 1.5" geometricStiffness="Exact"/>
    <RestShapeSpringsForceField template="Vec1" stiffness="50 20 30 10"/>
    <ConstantForceField template="Vec1" indices="1" force="0.7"/>
  </Node>
</Node>)",
     0.2, 12},
    {"DistanceOfFrameOriginsComputeDistance", R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames"
      position="0 0 0 0 0 0 1   1 0 0 0.3826834 0 0 0.9238795   1 1 0.5 0 0 0 1"/>
  <EdgeSetTopologyContainer edges="0 1  1 2  2 0"/>
  <Node name="distances">
    <MechanicalObject template="Vec1"/>
    <DistanceMapping template="Rigid3,Vec1" computeDistance="1" applyRestPosition="1"/>
    <RestShapeSpringsForceField template="Vec1" stiffness="40"/>
    <ConstantForceField template="Vec1" forces="1 -0.5 0.3"/>
  </Node>
</Node>)",
     0.3, 18},
    {"RigidPlanarFramesCarryingPoints", R"(
<Node name="root" gravity="0.4 -9.81 3">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid2d" name="frames" position="0 0 0.3  1.5 0.2 -0.8"/>
  <UniformMass vertexMass="0.5 1 0.1"/>
  <ConstantForceField indices="1" force="0.3 -0.2 0.7"/>
  <Node name="points">
    <MechanicalObject template="Vec2" position="1 0  0 1  2 0.5  1.5 -1"/>
    <RigidMapping rigidIndexPerPoint="0 0 1 1"/>
    <UniformMass vertexMass="0.2"/>
    <SpringForceField spring="0 2 80 0 1  1 3 30 0 2"/>
    <RestShapeSpringsForceField template="Vec2" stiffness="15"/>
    <ConstantForceField indices="0" forces="1 -1"/>
  </Node>
</Node>)",
     0.3, 6},
};

class MappedHarness : public ::testing::TestWithParam<MappedScene> {};

TEST_P(MappedHarness, ForcesAndStiffnessMatchTheEnergyThroughTheMapping) {
    const MappedScene& scene = GetParam();
    auto sim = test::makeSimulation(scene.xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    ASSERT_EQ(system.dofCount(), scene.independentDofs) << "only independent DOFs are unknowns";
    ASSERT_FALSE(system.mappedSpace().empty());
    Configuration q;
    DofVector v;
    system.gather(q, v);
    int mapped = 0;
    for (const ForceField* ff : system.forceFields) {
        mapped +=
            dynamic_cast<const MappedForceField*>(ff) != nullptr || dynamic_cast<const MappedMass*>(ff) != nullptr;
        for (unsigned seed = 1; seed <= 3; ++seed) {
            const Configuration qp = testing::perturbed(system, q, scene.amplitude, seed);
            const testing::DerivativeCheck r =
                testing::checkForceField(*ff, system, qp, {.step = 1e-6, .tolerance = 2e-6});
            EXPECT_TRUE(r.passed) << ff->path() << " seed " << seed << ": force error " << r.forceError
                                  << ", stiffness error " << r.stiffnessError << ", asymmetry " << r.symmetryError
                                  << ", combined " << r.combinedError << "; worst " << r.worst;
        }
    }
    EXPECT_GT(mapped, 0) << "no force field of the scene was listed through the mapping";
}

INSTANTIATE_TEST_SUITE_P(Mappings, MappedHarness, ::testing::ValuesIn(mappedScenes),
                         [](const auto& info) { return std::string(info.param.name); });

// The mapped positions are phi of the independent ones, here checked against
// a linear field: a barycentric mapping reproduces any affine displacement
// exactly, inside the elements and (extended) outside them.
void expectAffineFieldReproduced(const std::string& parent, const std::string& points) {
    auto sim = test::makeSimulation(R"(<Node name="root"><StaticSolver/><SparseLDLSolver/>)" + parent +
                                    R"(<Node name="mapped"><MechanicalObject name="points" position=")" + points +
                                    R"("/><BarycentricMapping/></Node></Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    Mat3 a;
    a << 1.1, 0.2, -0.3, 0.05, 0.9, 0.4, -0.2, 0.1, 1.3;
    const Vec3 b(0.3, -0.7, 2.0);
    const MechanicalState& in = *system.states.front();
    for (int i = 0; i < in.size(); ++i)
        q.set<Vec3Types>(in.layout(), static_cast<Index>(i), a * q.point(in.layout(), static_cast<Index>(i)) + b);
    system.publishMapped(q, v);
    const auto& out = test::componentAt<MechanicalState>(*sim, "/root/mapped/points");
    const std::vector<Vec3> rest = out.restCenters(), now = out.centers();
    ASSERT_EQ(rest.size(), now.size());
    for (std::size_t k = 0; k < rest.size(); ++k)
        EXPECT_LT((now[k] - (a * rest[k] + b)).norm(), 1e-12) << "point " << k;
}

TEST(BarycentricPatch, TetrahedraReproduceAnAffineField) {
    expectAffineFieldReproduced(R"(<MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1"/>
        <MeshTopology tetrahedra="0 1 2 3  1 2 3 4"/>)",
                                "0.1 0.2 0.3  0.6 0.5 0.4  0.25 0.25 0.25  1.5 -0.2 0.1  0.3 0.3 0.39");
}

TEST(BarycentricPatch, DistortedHexahedraReproduceAnAffineField) {
    // Trilinear cells reproduce affine fields too, also when distorted.
    expectAffineFieldReproduced(
        R"(<MechanicalObject position="0 0 0  1 0 0  1.2 1 0  0 1.1 0  0 0 1  1 0.1 1.1  1 1 1  0 1 1"/>
        <MeshTopology hexahedra="0 1 2 3 4 5 6 7"/>)",
        "0.5 0.5 0.5  0.1 0.9 0.2  0.9 0.1 0.8  1.3 0.5 0.5");
}

TEST(BarycentricPatch, GridCellsReproduceAnAffineField) {
    expectAffineFieldReproduced(R"(<RegularGridTopology n="4 3 2" min="0 0 0" max="3 2 1"/><MechanicalObject/>)",
                                "0.5 0.5 0.5  2.9 1.9 0.9  1.0 1.0 0.0  1.7 0.2 0.6");
}

// In a grid, SOFA embeds the output in the grid's own geometry: the state's
// dx moves the grid, and the embedded points with it.
TEST(BarycentricPatch, AGridsStateShiftedByDxCarriesItsPoints) {
    auto sim = test::makeSimulation(R"(<Node name="root"><StaticSolver/><SparseLDLSolver/>
  <RegularGridTopology n="3 2 2" min="0 0 0" max="2 1 1"/><MechanicalObject name="grid" dx="5" dy="-1"/>
  <Node name="mapped"><MechanicalObject name="points" position="0.5 0.5 0.5  1.7 0.2 0.9"/><BarycentricMapping/></Node>
</Node>)");
    const auto& out = test::componentAt<MechanicalState>(*sim, "/root/mapped/points");
    const std::vector<Vec3> now = out.centers();
    EXPECT_LT((now[0] - Vec3(5.5, -0.5, 0.5)).norm(), 1e-12);
    EXPECT_LT((now[1] - Vec3(6.7, -0.8, 0.9)).norm(), 1e-12);
}

TEST(BarycentricPatch, TrianglesReproduceAnAffineFieldInTheirPlane) {
    expectAffineFieldReproduced(R"(<MechanicalObject position="0 0 0  1 0 0  1 1 0  0 1 0"/>
        <MeshTopology triangles="0 1 2  0 2 3"/>)",
                                "0.7 0.2 0  0.2 0.6 0  1.2 0.5 0");
}

/// |gradient| after each Newton step of the static problem of `xml`, with a
/// dense Hessian and full steps, so the convergence rate is the Hessian's alone.
std::vector<double> newtonResidualsOf(const std::string& xml, int maxIterations) {
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v, g;
    system.gather(q, v);
    StaticObjective objective(system);
    std::vector<double> residuals;
    for (int it = 0; it < maxIterations; ++it) {
        objective.gradient(q, g);
        residuals.push_back(g.norm());
        if (g.norm() < 1e-13)
            break;
        DenseAccumulator h(system.dofCount());
        system.addStiffness(q, h, 1.0);
        const DofVector dx = h.matrix.ldlt().solve(-g);
        Configuration next;
        system.retract(q, dx, 1.0, next);
        q = next;
    }
    return residuals;
}

/// Checks the rates log(r_k+1) / log(r_k) (residuals scaled by the first)
/// once in the quadratic basin: 2 for Newton; measured, not assumed.
void expectQuadraticConvergence(const std::vector<double>& r, const char* through) {
    ASSERT_GE(r.size(), 4u);
    ASSERT_LT(r.back(), 1e-12) << "Newton did not converge";
    int quadraticSteps = 0;
    for (std::size_t k = 1; k + 1 < r.size(); ++k) {
        const double rate = std::log(r[k + 1] / r[0]) / std::log(r[k] / r[0]);
        if (r[k] / r[0] < 1e-2 && r[k + 1] > 1e-13) {
            std::printf("Newton through %s: |g| %.3g -> %.3g, rate %.2f\n", through, r[k], r[k + 1], rate);
            EXPECT_GT(rate, 1.8) << "step " << k << ": residual " << r[k] << " -> " << r[k + 1];
            ++quadraticSteps;
        }
    }
    EXPECT_GE(quadraticSteps, 1);
}

/// A rigid body under loads on mapped points.
std::vector<double> newtonResiduals(const std::string& geometricStiffness) {
    return newtonResidualsOf(R"(
<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="body" position="0 0 0 0 0 0 1"/>
  <RestShapeSpringsForceField stiffness="20" angularStiffness="2"/>
  <Node name="points">
    <MechanicalObject position="1 0 0  0 1 0  0 0 1  -1 -1 0"/>
    <RigidMapping geometricStiffness=")" +
                                 geometricStiffness + R"("/>
    <ConstantForceField indices="0 1 2 3" forces="0 1 0  -0.7 0 0.3  0 -0.3 0.7  0.3 0.3 -0.3"/>
  </Node>
</Node>)",
                             12);
}

TEST(RigidMappingNewton, ExactGeometricStiffnessConvergesQuadratically) {
    const std::vector<double> r = newtonResiduals("Exact");
    expectQuadraticConvergence(r, "RigidMapping");
    RecordProperty("iterations", static_cast<int>(r.size()));
}

/// A planar frame turned by loads on points it carries, against springs to their rest positions.
TEST(RigidMappingNewton, PlanarFramesConvergeQuadratically) {
    const std::vector<double> r = newtonResidualsOf(R"(
<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid2d" name="body" position="0.2 -0.1 0.4"/>
  <Node name="points">
    <MechanicalObject template="Vec2" position="1 0  0 1  -1 -0.5"/>
    <RigidMapping/>
    <RestShapeSpringsForceField template="Vec2" stiffness="3" points="0 2"/>
    <ConstantForceField indices="0 1 2" forces="0 2  -1.5 0  0.5 -0.8"/>
  </Node>
</Node>)",
                                                    12);
    expectQuadraticConvergence(r, "RigidMapping (planar)");
}

TEST(RigidMappingNewton, WithoutGeometricStiffnessConvergesOnlyLinearly) {
    const std::vector<double> r = newtonResiduals("None");
    ASSERT_GE(r.size(), 8u);
    // The Hessian misses sum g . d2phi: the residual contracts by a constant
    // factor per step (measured 0.7 here), where the exact Hessian squares it.
    for (std::size_t k = 2; k + 1 < r.size(); ++k) {
        const double ratio = r[k + 1] / r[k];
        EXPECT_GT(ratio, 0.3) << "step " << k;
        EXPECT_LT(ratio, 0.95) << "step " << k;
    }
    EXPECT_GT(r.size(), newtonResiduals("Exact").size());
}

/// |gradient| per Newton step of a net of points held by stiff springs on
/// the distances between them (DistanceMapping), pulled by loads.
std::vector<double> distanceNewtonResiduals(const std::string& geometricStiffness) {
    return newtonResidualsOf(R"(
<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0"/>
  <EdgeSetTopologyContainer edges="0 1  1 2  2 3  3 0  0 2"/>
  <RestShapeSpringsForceField stiffness="1" points="0"/>
  <ConstantForceField indices="1 2 3" forces="0.8 -0.3 0.2  0.5 0.9 -0.4  -0.6 0.7 0.3"/>
  <Node name="distances">
    <MechanicalObject template="Vec1"/>
    <DistanceMapping geometricStiffness=")" +
                                 geometricStiffness + R"("/>
    <RestShapeSpringsForceField template="Vec1" stiffness="20"/>
  </Node>
</Node>)",
                             30);
}

TEST(DistanceMappingNewton, ExactGeometricStiffnessConvergesQuadratically) {
    expectQuadraticConvergence(distanceNewtonResiduals("Exact"), "DistanceMapping");
}

TEST(DistanceMappingNewton, WithoutGeometricStiffnessNeedsMoreSteps) {
    const std::vector<double> exact = distanceNewtonResiduals("Exact");
    const std::vector<double> none = distanceNewtonResiduals("None");
    EXPECT_GT(none.size(), exact.size());
}

// A pendulum whose rod is a stiff spring on a DistanceMapping's output: under
// implicit Euler the bob swings and its distance to the pivot stays the rod's
// length (to the spring's stretch under the load, m (g + v^2/L) / k).
TEST(DistanceMappingPendulum, KeepsItsLength) {
    auto sim = test::makeSimulation(R"(
<Node name="root" gravity="0 -9.81 0" dt="0.005">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <EdgeSetTopologyContainer edges="0 1"/>
  <UniformMass vertexMass="0.1"/>
  <FixedProjectiveConstraint indices="0"/>
  <Node name="rod">
    <MechanicalObject template="Vec1" name="elongation"/>
    <DistanceMapping/>
    <RestShapeSpringsForceField template="Vec1" stiffness="1e5"/>
  </Node>
</Node>)");
    const auto& dofs = test::componentAt<MechanicalState>(*sim, "/root/dofs");
    double lowest = 0;
    for (int n = 0; n < 400; ++n) {
        sim->step();
        const Vec3 bob = dofs.centers()[1];
        lowest = std::min(lowest, bob.y());
        EXPECT_NEAR(bob.norm(), 1.0, 1e-4) << "step " << n;
    }
    EXPECT_LT(lowest, -0.99) << "the bob swung down through the bottom";
}

// A mass on a mapped state is J^T M J: point masses on a rigid body give its
// mass, static moment and inertia about the frame's origin (the points given
// in world coordinates).
TEST(MappedMass, PointMassesOnARigidBodyGiveItsInertia) {
    auto sim = test::makeSimulation(R"(
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="body" position="0.5 0 0 0 0 0.3826834 0.9238795"/>
  <Node name="points">
    <MechanicalObject position="1 0 0  0 1 0  0.3 0.2 1"/>
    <RigidMapping globalToLocalCoords="true"/>
    <UniformMass vertexMass="0.7"/>
  </Node>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DenseAccumulator m(system.dofCount());
    system.addMassMatrix(q, m, 1.0);
    Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
    const Vec3 c(0.5, 0, 0);
    for (const Vec3& p : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.3, 0.2, 1)}) {
        Mat3 ax;
        const Vec3 a = p - c;
        ax << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
        Eigen::Matrix<double, 3, 6> j;
        j << Mat3::Identity(), -ax;
        expected += 0.7 * j.transpose() * j;
    }
    EXPECT_LT((m.matrix - expected).cwiseAbs().maxCoeff(), 1e-12) << m.matrix;
    // The kinetic energy of a twist is the points' 1/2 m |v + w x a|^2.
    DofVector twist(6);
    twist << 0.1, -0.2, 0.3, 0.4, 0.5, -0.6;
    EXPECT_NEAR(system.kineticEnergy(q, twist), 0.5 * twist.dot(expected * twist), 1e-12);
}

// A rigid body whose weight is carried by mapped point masses falls freely:
// one backward Euler step from rest gives v = g h exactly, and no rotation.
TEST(MappedMass, MappedWeightMakesTheBodyFall) {
    auto sim = test::makeSimulation(R"(
<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="body" position="0 0 0 0 0 0 1"/>
  <Node name="points">
    <MechanicalObject name="dofs" position="1 0 0  -1 0 0  0 1 0  0 -1 0"/>
    <RigidMapping/>
    <UniformMass vertexMass="0.25"/>
  </Node>
</Node>)");
    sim->step();
    const auto& body = test::componentAt<MechanicalState>(*sim, "/root/body");
    DofVector vel(6);
    body.writeVelocities(vel.data());
    EXPECT_NEAR(vel[2], -9.81 * 0.01, 1e-12);
    EXPECT_LT(vel.segment<3>(3).norm(), 1e-12);
    // The mapped points were published with the body.
    const auto& points = test::componentAt<MechanicalState>(*sim, "/root/points/dofs");
    for (const Vec3& p : points.centers())
        EXPECT_NEAR(p.z(), -9.81 * 0.01 * 0.01, 1e-12);
}

} // namespace
} // namespace flexgraph
