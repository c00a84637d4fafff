// SparseGridMultipleTopology's regions and the coefficients SOFA's hexahedra
// read from a sparse grid (docs/verification.md, "Sparse grids with
// regions"):
//   merge         the coefficients of two nested boxes, cell by cell and
//                 averaged to the coarse grid, worked out by hand from SOFA's
//                 merge rule (later region wins inside; on a surface the mean
//                 of the old and the new coefficient);
//   series bar    a bar of two materials (regions) under an end load, with
//                 HexahedronFEMForceField: the extension F/E (L1/c1 + L2/c2)
//                 of two springs in series; on a plain sparse grid one cell
//                 thick every cell is on the boundary and weighs 0.5 (SOFA);
//   mass          HexahedronFEMForceFieldAndMass weighs each region's cells by
//                 its mass coefficient;
//   ramification  a cell holding two separate pieces of material is refused.

#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "components/topology/SparseGridTopology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// An axis-aligned box [lo, hi] as an OBJ of 12 outward triangles, written to `path`.
std::string writeBox(const std::string& folder, const std::string& name, const Vec3& lo, const Vec3& hi) {
    std::ostringstream obj;
    obj.precision(17);
    for (int k = 0; k < 8; ++k) // corner k: bit 0 x, bit 1 y, bit 2 z
        obj << "v " << ((k & 1) ? hi.x() : lo.x()) << " " << ((k & 2) ? hi.y() : lo.y()) << " "
            << ((k & 4) ? hi.z() : lo.z()) << "\n";
    // faces counter-clockwise seen from outside (1-based corners)
    obj << "f 1 3 4\nf 1 4 2\n"  // z = lo
        << "f 5 6 8\nf 5 8 7\n"  // z = hi
        << "f 1 2 6\nf 1 6 5\n"  // y = lo
        << "f 3 7 8\nf 3 8 4\n"  // y = hi
        << "f 1 5 7\nf 1 7 3\n"  // x = lo
        << "f 2 4 8\nf 2 8 6\n"; // x = hi
    const std::string path = folder + "/" + name + ".obj";
    test::writeFile(path, obj.str());
    return path;
}

/// The hexahedron of `grid` over regular cell (i, j, k).
std::size_t hexahedronAt(const SparseGridTopology& grid, Index i, Index j, Index k) {
    const std::size_t cell = grid.grid().cell(i, j, k);
    for (std::size_t h = 0; h < grid.regularCells().size(); ++h)
        if (grid.regularCells()[h] == cell)
            return h;
    ADD_FAILURE() << "no hexahedron over cell " << i << " " << j << " " << k;
    return 0;
}

struct NestedBoxes {
    std::string folder = test::temporaryFolder("sparse-grid-multiple");
    std::string outer = writeBox(folder, "outer", Vec3(0.05, 0.05, 0.05), Vec3(3.95, 3.95, 3.95));
    std::string inner = writeBox(folder, "inner", Vec3(1.05, 1.05, 1.05), Vec3(2.95, 2.95, 2.95));

    std::unique_ptr<Simulation> grid(const std::string& extra) const {
        return test::makeSimulation(R"(<Node name="root">
  <SparseGridMultipleTopology name="grid" n="5 5 5" min="0 0 0" max="4 4 4" nbVirtualFinerLevels="1"
      finestConnectivity="false" fileTopologies=")" +
                                    outer + " " + inner + R"(" stiffnessCoefs="1 50" massCoefs="2 3" )" + extra +
                                    R"(/>
  <MechanicalObject name="dofs"/>
</Node>)");
    }
};

// Cells of 1 m, sub-cells of 0.5 m. The outer box's surface lies in the
// sub-cells of index 0 and 7 along an axis, the inner one's in 2 and 5.
TEST(SparseGridMultiple, CoefficientsMergeAsSofaMergesThem) {
    const NestedBoxes boxes;
    struct Case {
        const char* extra;
        double innerSurface, outerSurface; // stiffness of a sub-cell on each surface
        double innerSurfaceMass;
    };
    for (const Case& c : {Case{"", 25.5, 0.5, 2.5}, Case{"erasePreviousCoef=\"true\"", 50, 1, 3},
                          Case{"fillWeighted=\"false\"", 50, 1, 3}}) {
        SCOPED_TRACE(c.extra);
        auto sim = boxes.grid(c.extra);
        const auto& g = test::componentAt<SparseGridTopology>(*sim, "/grid");
        EXPECT_EQ(g.hexahedra().size(), 64u);
        const std::size_t centre = hexahedronAt(g, 1, 1, 1), corner = hexahedronAt(g, 0, 0, 0);
        // sub-cell (1, 1, 1) of cell (1, 1, 1) is inside the inner box; (0, 1, 1) is on its surface
        EXPECT_EQ(g.finerStiffnessCoefficient(centre, 1, {1, 1, 1}), 50);
        EXPECT_EQ(g.finerMassCoefficient(centre, 1, {1, 1, 1}), 3);
        EXPECT_EQ(g.finerStiffnessCoefficient(centre, 1, {0, 1, 1}), c.innerSurface);
        EXPECT_EQ(g.finerMassCoefficient(centre, 1, {0, 1, 1}), c.innerSurfaceMass);
        EXPECT_EQ(g.finerStiffnessCoefficient(corner, 1, {1, 1, 1}), 1); // inside the outer box only
        EXPECT_EQ(g.finerStiffnessCoefficient(corner, 1, {0, 1, 1}), c.outerSurface);
        // the coarse cells: the mean of their 8 sub-cells
        EXPECT_DOUBLE_EQ(g.stiffnessCoefficients()[centre], (7 * c.innerSurface + 50) / 8);
        EXPECT_DOUBLE_EQ(g.massCoefficients()[centre], (7 * c.innerSurfaceMass + 3) / 8);
        EXPECT_DOUBLE_EQ(g.stiffnessCoefficients()[corner], (7 * c.outerSurface + 1) / 8);
    }
}

TEST(SparseGridMultiple, ACellHoldingSeparatePiecesIsRefused) {
    const std::string folder = test::temporaryFolder("sparse-grid-pieces");
    const std::string a = writeBox(folder, "a", Vec3(0.05, 0.05, 0.05), Vec3(0.45, 0.45, 0.45));
    const std::string b = writeBox(folder, "b", Vec3(0.55, 0.55, 0.55), Vec3(0.95, 0.95, 0.95));
    const auto scene = [&](const std::string& extra) {
        return R"(<Node name="root">
  <SparseGridMultipleTopology name="grid" n="2 2 2" min="0 0 0" max="1 1 1" nbVirtualFinerLevels="1"
      finestConnectivity="false" fileTopologies=")" +
               a + " " + b + R"(" stiffnessCoefs="1 2" massCoefs="1 1" )" + extra + R"(/>
  <MechanicalObject name="dofs"/>
</Node>)";
    };
    try {
        test::makeSimulation(scene(""));
        ADD_FAILURE() << "the grid was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("separate pieces"), std::string::npos) << e.what();
    }
    auto kept = test::makeSimulation(scene("computeRamifications=\"false\""));
    EXPECT_EQ(test::componentAt<SparseGridTopology>(*kept, "/grid").hexahedra().size(), 1u);
}

// ---- a bar of two materials ----------------------------------------------------

/// The bar [0, 4] x [0, 1] x [0, 1] m, four cells along x; nodes numbered x
/// slowest (SparseGridTopology.h), so the x = 0 end is nodes 0-3, x = 4 is 16-19.
std::string barScene(const std::string& topology, const std::string& forceField) {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  )" + topology +
           R"(
  <MechanicalObject name="dofs"/>
  )" + forceField +
           R"(
  <FixedProjectiveConstraint indices="0 1 2 3"/>
  <ConstantForceField indices="16 17 18 19" totalForce="2 0 0"/>
</Node>)";
}

double endDisplacement(Simulation& sim) {
    const std::vector<Vec3>& x = test::componentAt<MechanicalObject3>(sim, "/dofs").d_position.value();
    double mean = 0;
    for (int n = 16; n < 20; ++n)
        mean += (x[std::size_t(n)].x() - 4) / 4;
    return mean;
}

TEST(SparseGridMultiple, TwoMaterialsInSeries) {
    const std::string folder = test::temporaryFolder("sparse-grid-bar");
    const std::string bar = writeBox(folder, "bar", Vec3(0.02, 0.02, 0.02), Vec3(3.98, 0.98, 0.98));
    const std::string stiff = writeBox(folder, "stiff", Vec3(2.02, 0.04, 0.04), Vec3(3.96, 0.96, 0.96));
    const std::string grid = R"(<SparseGridMultipleTopology name="grid" n="5 2 2" min="0 0 0" max="4 1 1"
      finestConnectivity="false" fillWeighted="false" fileTopologies=")" +
                             bar + " " + stiff + R"(" stiffnessCoefs="1 4" massCoefs="1 3"/>)";
    const double E = 1000, F = 2;
    {
        auto sim = test::makeSimulation(
            barScene(grid, R"(<HexahedronFEMForceField youngModulus="1000" poissonRatio="0" method="small"/>)"));
        sim->step();
        const double expected = F / E * (2.0 / 1 + 2.0 / 4); // cells x < 2 weigh 1, x > 2 weigh 4
        std::printf("two materials in series: end displacement %.12e m (closed form %.12e), %ld Newton "
                    "iterations\n",
                    endDisplacement(*sim), expected, sim->statistics().newtonIterations);
        EXPECT_NEAR(endDisplacement(*sim), expected, 1e-12 * expected);
    }
    {
        // a plain sparse grid one cell thick: every cell is on the surface, so weighs 0.5 (SOFA's fillWeighted)
        auto sim = test::makeSimulation(barScene(R"(<SparseGridTopology name="grid" n="5 2 2" min="0 0 0"
      max="4 1 1" fileTopology=")" + bar + R"("/>)",
                                                 R"(<HexahedronFEMForceField youngModulus="1000" poissonRatio="0"
      method="small"/>)"));
        sim->step();
        const double expected = F / E * 4 / 0.5;
        std::printf("plain sparse grid, boundary cells at 0.5: end displacement %.12e m (closed form %.12e)\n",
                    endDisplacement(*sim), expected);
        EXPECT_NEAR(endDisplacement(*sim), expected, 1e-12 * expected);
    }
    {
        // the mass: rho (V1 c1 + V2 c2), c = 1 for x < 2 and 3 for x > 2
        auto sim = test::makeSimulation(
            barScene(grid, R"(<HexahedronFEMForceFieldAndMass youngModulus="1000" poissonRatio="0" method="small"
      density="10"/>)"));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        for (Eigen::Index n = 0; n < v.size() / 3; ++n)
            v.segment<3>(3 * n) = Vec3(1, 0, 0);
        const double kinetic = system.masses.front()->kineticEnergy(q, v);
        EXPECT_NEAR(kinetic, 0.5 * 10 * (2 * 1 + 2 * 3), 1e-12);
    }
}

} // namespace
} // namespace flexgraph
