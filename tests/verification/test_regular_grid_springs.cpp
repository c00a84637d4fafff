// RegularGridSpringForceField (SOFA's grid springs):
//  - the spring count of each family on a 3 x 2 x 2 grid (lines, face and
//    cell diagonals), and a flat grid has no spring across its flat axis;
//  - a uniform stretch of the grid along x by (1 + e) stores the closed-form
//    energy sum over springs of 1/2 (K / L) (l - L)^2;
//  - the finite-difference harness at perturbed configurations.

#include <cmath>

#include <gtest/gtest.h>

#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::string grid(const std::string& n, const std::string& springs) {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" n=")" +
           n + R"(" min="0 0 0" max="2 0.5 0.25"/>
  <MechanicalObject name="dofs"/>
  <UniformMass vertexMass="0.1"/>
  )" + springs +
           "\n</Node>";
}

TEST(RegularGridSprings, StretchedGridStoresTheClosedFormEnergy) {
    const double K = 200, e = 0.01, dx = 1, dy = 0.5, dz = 0.25;
    auto sim = test::makeSimulation(
        grid("3 2 2", "<RegularGridSpringForceField name=\"springs\" stiffness=\"200\" damping=\"0\"/>"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    for (std::size_t c = 0; c < q.q.size(); c += 3)
        q.q[c] *= 1 + e;
    const auto spring = [&](double lx, double ly, double lz) {
        const double rest = std::sqrt(lx * lx + ly * ly + lz * lz);
        const double stretched = std::sqrt((1 + e) * (1 + e) * lx * lx + ly * ly + lz * lz);
        return 0.5 * K / rest * (stretched - rest) * (stretched - rest);
    };
    // 3 x 2 x 2 nodes: lines 2*2*2 (x) + 3*1*2 (y) + 3*2*1 (z); faces xy 2*1*2, xz 2*2*1, yz 3*1*1
    // cells (each face and cell family has 2 or 4 diagonals of one length).
    const double expected = 8 * spring(dx, 0, 0) + 6 * spring(0, dy, 0) + 6 * spring(0, 0, dz) +
                            2 * 4 * spring(dx, dy, 0) + 2 * 4 * spring(dx, 0, dz) + 2 * 3 * spring(0, dy, dz) +
                            4 * 2 * spring(dx, dy, dz);
    const ForceField& springs = test::componentAt<ForceField>(*sim, "/springs");
    EXPECT_NEAR(springs.energy(q), expected, 1e-12 * expected);
    EXPECT_GT(expected, 0);
}

TEST(RegularGridSprings, FamiliesAndFlatGrids) {
    // Only lines (quads and cubes switched off), on a flat 3 x 3 x 1 grid: 2*3 + 3*2 = 12 springs,
    // and none along the flat z axis.
    auto sim = test::makeSimulation(
        grid("3 3 1", "<RegularGridSpringForceField name=\"springs\" linesStiffness=\"50\" quadsStiffness=\"0\" "
                      "quadsDamping=\"0\" cubesStiffness=\"0\" cubesDamping=\"0\" damping=\"0\"/>"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    // Move the centre node (1, 1, 0) by 0.1 along z: its four lines stretch to sqrt(L^2 + 0.01).
    q.q[3 * 4 + 2] += 0.1;
    const double lx = 1, ly = 0.25; // 3 nodes over 2 m and over 0.5 m
    const auto stretch = [](double L) {
        const double l = std::sqrt(L * L + 0.01);
        return 0.5 * 50 / L * (l - L) * (l - L);
    };
    const ForceField& springs = test::componentAt<ForceField>(*sim, "/springs");
    EXPECT_NEAR(springs.energy(q), 2 * stretch(lx) + 2 * stretch(ly), 1e-14);
}

TEST(RegularGridSprings, DerivativesMatchFiniteDifferences) {
    auto sim = test::makeSimulation(
        grid("3 2 2", "<RegularGridSpringForceField stiffness=\"300\" damping=\"2\" cubesStiffness=\"120\"/>"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const Configuration qp = testing::perturbed(system, q, 0.05, seed);
        for (const ForceField* ff : system.forceFields) {
            const testing::DerivativeCheck r = testing::checkForceField(*ff, system, qp);
            EXPECT_TRUE(r.passed) << ff->path() << " seed " << seed << ": force error " << r.forceError
                                  << ", stiffness error " << r.stiffnessError << "; worst " << r.worst;
        }
    }
}

} // namespace
} // namespace flexgraph
