// NonUniformHexahedronFEMForceFieldAndMass: coarse hexahedra of a sparse grid
// with the stiffness and mass of their sub-cells inside the voxelised
// surface. Checked: with every sub-cell inside, the element is the uniform
// one (stiffness, mass and a static deflection to round-off); the mass is the
// density times the voxelised volume, counted here from the geometry of a box
// surface whose faces cut through fine cells; the finite-difference harness;
// no elastic energy or force under rigid motions with partly filled cells; a
// free fall as backward Euler predicts.

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/DenseMass.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double density = 900; // kg/m^3

/// The outward quads of the box [lo, hi]^3, as SparseGridTopology's surface.
std::string boxSurface(const Vec3& lo, const Vec3& hi) {
    std::string points;
    for (int k = 0; k < 2; ++k)
        for (int c : {0, 1, 3, 2}) { // corners 0 1 2 3 of a face: (lo,lo) (hi,lo) (hi,hi) (lo,hi)
            const int i = c & 1, j = c >> 1;
            points += printValue(Vec3(i ? hi.x() : lo.x(), j ? hi.y() : lo.y(), k ? hi.z() : lo.z())) + "  ";
        }
    return "position=\"" + points + "\" quads=\"0 3 2 1  4 5 6 7  0 1 5 4  3 7 6 2  0 4 7 3  1 2 6 5\"";
}

std::string scene(const std::string& grid, const std::string& force, const std::string& more = "",
                  const std::string& solver = "<EulerImplicitSolver rayleighMass=\"0\" rayleighStiffness=\"0\"/>") {
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  )" + solver +
           R"(
  <SparseLDLSolver/>
  <SparseGridTopology name="grid" )" +
           grid + R"(/>
  <MechanicalObject name="dofs"/>
  )" + force +
           more + "\n</Node>";
}

std::string nonUniform(int levels, const std::string& extra = "") {
    return "<NonUniformHexahedronFEMForceFieldAndMass name=\"fem\" nbVirtualFinerLevels=\"" + std::to_string(levels) +
           "\" youngModulus=\"3e4\" poissonRatio=\"0.3\" density=\"900\" " + extra + "/>";
}

/// The surface [0.2, 0.8]^3 on the grid [0, 1]^3 of 2 x 2 x 2 cells.
std::string cutBox(int levels, const std::string& extra = "") {
    return boxSurface(Vec3::Constant(0.2), Vec3::Constant(0.8)) +
           " n=\"3 3 3\" min=\"0 0 0\" max=\"1 1 1\" nbVirtualFinerLevels=\"" + std::to_string(levels) + "\" " + extra;
}

Eigen::MatrixXd assembled(MechanicalSystem& system, bool mass, const Configuration* at = nullptr) {
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DenseAccumulator m(system.dofCount());
    if (mass)
        system.addMassMatrix(at ? *at : q, m, 1.0);
    else
        for (const ForceField* f : system.forceFields)
            f->addStiffness(at ? *at : q, m, 1.0);
    return m.matrix;
}

using test::totalMass;

using test::mapped;

/// A bar of 3 x 1 x 1 unit cells, the inside cells of a larger box surface:
/// every sub-cell of every level is inside.
const std::string bar =
    boxSurface(Vec3(-0.5, -0.5, -0.5), Vec3(3.5, 1.5, 1.5)) +
    " n=\"6 4 4\" min=\"-1 -1 -1\" max=\"4 2 2\" onlyInsideCells=\"true\" nbVirtualFinerLevels=\"2\"";
const std::string clampAndLoad = R"(
  <BoxROI name="clamp" box="-0.1 -0.1 -0.1 0.1 1.1 1.1"/>
  <FixedProjectiveConstraint indices="@clamp.indices"/>
  <BoxROI name="tip" box="2.9 -0.1 -0.1 3.1 1.1 1.1"/>
  <ConstantForceField indices="@tip.indices" force="0 -4 -25"/>)";

TEST(NonUniformHexahedron, WithEverySubCellInsideItIsTheUniformElement) {
    const std::string uniform = "<HexahedronFEMForceFieldAndMass name=\"fem\" youngModulus=\"3e4\" "
                                "poissonRatio=\"0.3\" density=\"900\"/>";
    const std::string plain = "<HexahedronFEMForceField name=\"fem\" youngModulus=\"3e4\" poissonRatio=\"0.3\"/>";
    auto coarse = test::makeSimulation(scene(bar, uniform));
    auto fine = test::makeSimulation(scene(bar, nonUniform(2)));
    ASSERT_EQ(test::firstSystem(*fine).dofCount(), 3 * 16);
    const Mat3 turn = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
    const Configuration bent = mapped(test::firstSystem(*fine), [&](const Vec3& x) -> Vec3 {
        return turn * Vec3(x.x(), x.y() + 0.05 * x.x() * x.x(), 1.1 * x.z());
    });
    double stiffness = 0, mass = 0;
    for (const Configuration* at : {static_cast<const Configuration*>(nullptr), &bent}) {
        const Eigen::MatrixXd k = assembled(test::firstSystem(*coarse), false, at);
        stiffness = std::max(stiffness, (assembled(test::firstSystem(*fine), false, at) - k).cwiseAbs().maxCoeff() /
                                            k.cwiseAbs().maxCoeff());
    }
    const Eigen::MatrixXd m = assembled(test::firstSystem(*coarse), true);
    mass = (assembled(test::firstSystem(*fine), true) - m).cwiseAbs().maxCoeff() / m.cwiseAbs().maxCoeff();
    // Statics: clamped at x = 0, loaded at the tip, no gravity; against HexahedronFEMForceField.
    const auto solve = [&](const std::string& force) {
        std::string text = scene(bar, force, clampAndLoad, "<StaticSolver/>");
        text.replace(text.find("0 0 -9.81"), 9, "0 0 0");
        auto sim = test::makeSimulation(text);
        sim->step();
        return test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    };
    const std::vector<Vec3> a = solve(plain), b = solve(nonUniform(2));
    const std::vector<Vec3> rest = test::componentAt<MechanicalObject3>(*fine, "/dofs").d_position.value();
    double deflection = 0, statics = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        deflection = std::max(deflection, (a[i] - rest[i]).norm());
        statics = std::max(statics, (a[i] - b[i]).norm());
    }
    std::printf("all sub-cells inside, 2 levels: |K - K_uniform| %.2e, |M - M_uniform| %.2e (relative); static tip "
                "deflection %.6f m, |x - x_HexahedronFEMForceField| %.2e m\n",
                stiffness, mass, deflection, statics);
    EXPECT_LT(stiffness, 1e-12);
    EXPECT_LT(mass, 1e-13);
    EXPECT_GT(deflection, 0.05);
    EXPECT_LT(statics, 1e-12 * deflection);
}

/// Cells of width w along one axis of [0, 1] that meet [0.2, 0.8], and that lie strictly inside it.
std::pair<int, int> cellsAlongAnAxis(double width) {
    int meet = 0, inside = 0;
    for (int i = 0; i * width < 1 - 1e-12; ++i) {
        const double lo = i * width, hi = lo + width;
        meet += hi >= 0.2 && lo <= 0.8;
        inside += lo > 0.2 && hi < 0.8;
    }
    return {meet, inside};
}

TEST(NonUniformHexahedron, MassIsDensityTimesTheVoxelisedVolume) {
    for (int levels : {0, 1, 2, 3})
        for (const std::string weighted : {"true", "false"}) {
            SCOPED_TRACE("levels " + std::to_string(levels) + " fillWeighted " + weighted);
            auto sim =
                test::makeSimulation(scene(cutBox(levels, "fillWeighted=\"" + weighted + "\""), nonUniform(levels)));
            const double width = 0.5 / (1 << levels);
            const auto [meet, inside] = cellsAlongAnAxis(width);
            const double insideCells = std::pow(inside, 3), boundaryCells = std::pow(meet, 3) - insideCells;
            const double volume = (insideCells + (weighted == "true" ? 0.5 : 1.0) * boundaryCells) * std::pow(width, 3);
            const double total = totalMass(assembled(test::firstSystem(*sim), true));
            std::printf("levels %d, fillWeighted %s: %g inside and %g boundary cells of %g m, volume %.9f m^3, "
                        "mass %.9f kg (rho V %.9f kg)\n",
                        levels, weighted.c_str(), insideCells, boundaryCells, width, volume, total, density * volume);
            EXPECT_NEAR(total, density * volume, 1e-12 * density * volume);
        }
}

/// The coarse trilinear field of the coarse state's nodal values `u` at X, on the grid [0, 1]^3 of 2 x 2 x 2 cells.
Vec3 coarseField(const std::vector<Vec3>& coarseNodes, const DofVector& u, const Vec3& x) {
    const Vec3 cell = (2 * x).array().floor().min(1).matrix();
    const Vec3 xi = 4 * x - 2 * cell - Vec3::Ones(); // natural coordinates in that cell
    Vec3 value = Vec3::Zero();
    for (std::size_t n = 0; n < coarseNodes.size(); ++n) {
        const Vec3 corner = 2 * coarseNodes[n] - cell; // 0 or 1 per axis at the cell's corners
        if ((corner.array() < -1e-9).any() || (corner.array() > 1 + 1e-9).any())
            continue;
        const Vec3 sign = 2 * corner - Vec3::Ones();
        value += (Vec3::Ones() + sign.cwiseProduct(xi)).prod() / 8 * u.segment<3>(3 * Index(n));
    }
    return value;
}

/// Linear elasticity (small) is a quadratic form, so the condensed element is
/// exact in this sense: its energy at coarse displacements u equals the fine
/// grid's (HexahedronFEMForceFieldAndMass on the sparse grid one level finer,
/// same surface, same weights) at the interpolated displacements P u, and so
/// does the kinetic energy of the consistent masses.
TEST(NonUniformHexahedron, EnergiesEqualTheFineGridsAtInterpolatedDisplacements) {
    auto coarse = test::makeSimulation(scene(cutBox(1), nonUniform(1, "method=\"small\"")));
    const std::string fineGrid =
        boxSurface(Vec3::Constant(0.2), Vec3::Constant(0.8)) + " n=\"5 5 5\" min=\"0 0 0\" max=\"1 1 1\"";
    auto fine = test::makeSimulation(scene(fineGrid, "<HexahedronFEMForceFieldAndMass name=\"fem\" method=\"small\" "
                                                     "youngModulus=\"3e4\" poissonRatio=\"0.3\" density=\"900\"/>"));
    MechanicalSystem& c = test::firstSystem(*coarse);
    MechanicalSystem& f = test::firstSystem(*fine);
    const std::vector<Vec3> coarseNodes = test::componentAt<MechanicalObject3>(*coarse, "/dofs").d_position.value();
    const std::vector<Vec3> fineNodes = test::componentAt<MechanicalObject3>(*fine, "/dofs").d_position.value();
    ASSERT_EQ(coarseNodes.size(), 27u);
    std::mt19937 random(4);
    std::uniform_real_distribution<double> draw(-0.05, 0.05);
    DofVector u(c.dofCount());
    for (int i = 0; i < u.size(); ++i)
        u[i] = draw(random);
    Configuration qc, qf;
    c.restConfiguration(qc);
    f.restConfiguration(qf);
    DofVector uf(f.dofCount());
    for (std::size_t n = 0; n < coarseNodes.size(); ++n)
        for (int k = 0; k < 3; ++k)
            qc.q[3 * n + k] += u[3 * Index(n) + k];
    for (std::size_t n = 0; n < fineNodes.size(); ++n) {
        uf.segment<3>(3 * Index(n)) = coarseField(coarseNodes, u, fineNodes[n]);
        for (int k = 0; k < 3; ++k)
            qf.q[3 * n + k] += uf[3 * Index(n) + k];
    }
    const double coarseEnergy = c.forceFields[1]->energy(qc), fineEnergy = f.forceFields[1]->energy(qf);
    const double coarseKinetic = c.kineticEnergy(qc, u), fineKinetic = f.kineticEnergy(qf, uf);
    std::printf("one level, small: elastic energy %.15g J (fine grid %.15g J), kinetic %.15g J (fine grid %.15g J)\n",
                coarseEnergy, fineEnergy, coarseKinetic, fineKinetic);
    EXPECT_NEAR(coarseEnergy, fineEnergy, 1e-12 * fineEnergy);
    EXPECT_NEAR(coarseKinetic, fineKinetic, 1e-12 * fineKinetic);
}

TEST(NonUniformHexahedron, DerivativesMatchFiniteDifferences) {
    for (const char* method : {"small", "large", "polar"}) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(
            scene(cutBox(2), nonUniform(2, std::string("method=\"") + method + "\" lumpedMass=\"true\"")));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Mat3 turn = Eigen::AngleAxisd(0.9, Vec3(0.3, 1, -0.4).normalized()).toRotationMatrix();
        const Configuration q = testing::perturbed(system,
                                                   mapped(system,
                                                          [&](const Vec3& x) -> Vec3 {
                                                              return turn * Vec3(1.15 * x.x() + 0.1 * x.y(),
                                                                                 0.95 * x.y(), x.z() - 0.1 * x.x());
                                                          }),
                                                   1e-3, 9);
        ASSERT_EQ(system.forceFields.size(), 2u);
        for (const ForceField* ff : system.forceFields) {
            const testing::DerivativeCheck r =
                testing::checkForceField(*ff, system, q, {.step = 1e-7, .tolerance = 1e-5});
            EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << ", asymmetry "
                                  << r.symmetryError << ", combined " << r.combinedError << " at " << r.worst;
            std::printf("%s %s: force %.2e, stiffness %.2e\n", method, ff == system.masses[0] ? "weight" : "elastic",
                        r.forceError, r.stiffnessError);
        }
    }
}

TEST(NonUniformHexahedron, RigidMotionsCarryNoElasticEnergyOrForce) {
    const Mat3 rotation = Eigen::AngleAxisd(2.4, Vec3(-1, 2, 0.7).normalized()).toRotationMatrix();
    for (const char* method : {"large", "polar"}) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(scene(cutBox(2), nonUniform(2, std::string("method=\"") + method + "\"")));
        MechanicalSystem& system = test::firstSystem(*sim);
        const ForceField& elastic = *system.forceFields[1];
        DofVector f = DofVector::Zero(system.dofCount());
        const double scaleEnergy = elastic.energyAndForce(
            mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(x.x(), 1.01 * x.y(), x.z()); }), f);
        const double scaleForce = f.cwiseAbs().maxCoeff();
        f.setZero();
        const double e = elastic.energyAndForce(
            mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + Vec3(1, 2, -3); }), f);
        std::printf("%s: rigid energy %.2e J (1 %% stretch %.2e J), force %.2e N (%.2e N)\n", method, e, scaleEnergy,
                    f.cwiseAbs().maxCoeff(), scaleForce);
        EXPECT_LT(std::abs(e), 1e-12 * scaleEnergy);
        EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9 * scaleForce);
    }
}

TEST(NonUniformHexahedron, AFreeBodyFallsAsBackwardEulerPredicts) {
    auto sim = test::makeSimulation(scene(cutBox(2), nonUniform(2)));
    const std::vector<Vec3> start = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    const int steps = 15;
    for (int n = 0; n < steps; ++n)
        sim->step();
    const double euler = -9.81 * 0.01 * 0.01 * steps * (steps + 1) / 2;
    const auto& now = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    for (std::size_t i = 0; i < now.size(); ++i)
        EXPECT_LT((now[i] - start[i] - Vec3(0, 0, euler)).norm(), 1e-12) << "point " << i;
}

TEST(NonUniformHexahedron, NoAllocationInATimeStep) {
    std::string text = scene(cutBox(2), nonUniform(2), "<FixedProjectiveConstraint indices=\"0 1 2\"/>");
    text.replace(text.find("<SparseLDLSolver/>"), 18, "<CholmodSolver/>");
    auto sim = test::makeSimulation(text);
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 10), 0);
}

} // namespace
} // namespace flexgraph
