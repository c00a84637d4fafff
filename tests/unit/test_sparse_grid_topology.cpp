// SparseGridTopology as a component: a cube surface fills the whole grid with
// RegularGridTopology's cells and corner order, SOFA's numbering (nodes by
// position, boundary cells first), the surface from a file or a loader by src,
// onlyInsideCells, fillWeighted, cellWidth, determinism, virtual finer levels
// that nest, and a free fall of springs on the grid carrying a mass and a
// barycentrically mapped surface.

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "components/topology/SparseGridTopology.h"
#include "framework/topology/Topology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const std::string cubeFile = std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/meshes/closed_cube.obj";

std::unique_ptr<Simulation> sparseGrid(const std::string& attributes, const std::string& more = "") {
    return test::makeSimulation(R"(<Node name="root">
  <SparseGridTopology name="grid" )" +
                                attributes + R"(/>
  <MechanicalObject name="dofs"/>)" +
                                more + "\n</Node>");
}

int count(const SparseGridTopology& g, CellKind kind) {
    return int(std::count(g.cellKinds().begin(), g.cellKinds().end(), kind));
}

TEST(SparseGrid, CubeFillsTheFullGridWithTheRegularGridsCells) {
    auto sim = sparseGrid(
        "fileTopology=\"" + cubeFile + "\" n=\"5 5 5\" min=\"0 0 0\" max=\"1 1 1\"",
        R"(<Node name="regular"><RegularGridTopology name="grid" n="5 5 5" min="0 0 0" max="1 1 1"/></Node>)");
    const auto& g = test::componentAt<SparseGridTopology>(*sim, "/grid");
    const Topology& regular = test::componentAt<Topology>(*sim, "/regular/grid");
    ASSERT_EQ(g.hexahedra().size(), 64u);
    ASSERT_EQ(g.points().size(), 125u);
    EXPECT_EQ(count(g, CellKind::Boundary), 64 - 8); // every cell with a face on the cube's faces
    EXPECT_EQ(count(g, CellKind::Inside), 8);
    // Each hexahedron is its regular cell, corner by corner (same positions, same order).
    for (std::size_t h = 0; h < 64; ++h) {
        const Hexahedron& cell = regular.hexahedra()[g.regularCells()[h]];
        for (int v = 0; v < 8; ++v)
            EXPECT_EQ(g.points()[g.hexahedra()[h][v]], regular.points()[cell[v]])
                << "hexahedron " << h << " corner " << v;
    }
    // The cells' faces and grid lines, each once; no triangles.
    EXPECT_EQ(g.quads().size(), 3u * 4 * 4 * 5);
    EXPECT_EQ(g.edges().size(), 3u * 5 * 5 * 4);
    EXPECT_TRUE(g.triangles().empty());
    // The state takes the nodes.
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value(), g.points());
}

TEST(SparseGrid, DefaultBoxIsTheSurfacesWidenedByOnePercent) {
    auto sim = sparseGrid("fileTopology=\"" + cubeFile + "\" n=\"5 5 5\"");
    const auto& g = test::componentAt<SparseGridTopology>(*sim, "/grid");
    EXPECT_EQ(g.grid().lo, Vec3::Constant(-0.01));
    EXPECT_EQ(g.grid().hi, Vec3::Constant(1.01));
    EXPECT_EQ(g.hexahedra().size(), 64u); // the outer cells straddle the faces, the inner 2 x 2 x 2 are inside
    EXPECT_EQ(count(g, CellKind::Inside), 8);
}

TEST(SparseGrid, NumbersNodesByPositionAndListsBoundaryCellsFirst) {
    // A cube seen by a finer grid in a box that cuts it: some cells are outside.
    auto sim = sparseGrid("fileTopology=\"" + cubeFile + "\" n=\"7 6 5\" min=\"-0.3 -0.2 -0.25\" max=\"1.4 1.3 1.2\"");
    const auto& g = test::componentAt<SparseGridTopology>(*sim, "/grid");
    ASSERT_LT(g.hexahedra().size(), g.grid().cellCount());
    for (std::size_t k = 1; k < g.points().size(); ++k) {
        const Vec3 &a = g.points()[k - 1], &b = g.points()[k];
        EXPECT_TRUE(std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end())) << k;
    }
    for (std::size_t h = 1; h < g.hexahedra().size(); ++h) {
        EXPECT_LE(g.cellKinds()[h - 1], g.cellKinds()[h]) << h; // Boundary < Inside
        if (g.cellKinds()[h - 1] == g.cellKinds()[h]) {
            EXPECT_LT(g.regularCells()[h - 1], g.regularCells()[h]);
        }
    }
    // Every node is used, every hexahedron is a positive axis-aligned box.
    std::vector<bool> used(g.points().size(), false);
    for (const Hexahedron& h : g.hexahedra()) {
        for (Index v : h)
            used[v] = true;
        const Vec3 diagonal = g.points()[h[6]] - g.points()[h[0]];
        EXPECT_TRUE((diagonal.array() > 0).all());
    }
    EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](bool u) { return u; }));
}

TEST(SparseGrid, SameResultRunAfterRunAndFromALoaderBySrc) {
    const std::string attributes = "n=\"6 7 5\" min=\"-0.15 -0.2 -0.1\" max=\"1.1 1.3 1.2\"";
    auto first = sparseGrid("fileTopology=\"" + cubeFile + "\" " + attributes);
    auto second = sparseGrid("fileTopology=\"" + cubeFile + "\" " + attributes);
    auto loaded = test::makeSimulation(R"(<Node name="root">
  <MeshOBJLoader name="loader" filename=")" +
                                       cubeFile + R"("/>
  <SparseGridTopology name="grid" src="@loader" )" +
                                       attributes + R"(/>
  <MechanicalObject name="dofs"/>
</Node>)");
    const auto& a = test::componentAt<SparseGridTopology>(*first, "/grid");
    for (Simulation* other : {second.get(), loaded.get()}) {
        const auto& b = test::componentAt<SparseGridTopology>(*other, "/grid");
        EXPECT_EQ(a.points(), b.points());
        EXPECT_EQ(a.hexahedra(), b.hexahedra());
        EXPECT_EQ(a.quads(), b.quads());
        EXPECT_EQ(a.edges(), b.edges());
    }
}

TEST(SparseGrid, OnlyInsideCellsFillWeightedAndCellWidth) {
    auto inner = sparseGrid("fileTopology=\"" + cubeFile + "\" n=\"5 5 5\" onlyInsideCells=\"true\"");
    const auto& in = test::componentAt<SparseGridTopology>(*inner, "/grid");
    EXPECT_EQ(in.hexahedra().size(), 8u);
    EXPECT_EQ(in.points().size(), 27u);

    auto weighted = sparseGrid("fileTopology=\"" + cubeFile + "\" n=\"5 5 5\"");
    const auto& w = test::componentAt<SparseGridTopology>(*weighted, "/grid");
    const std::vector<double> weights = w.stiffnessCoefficients();
    EXPECT_EQ(w.massCoefficients(), weights);
    for (std::size_t h = 0; h < weights.size(); ++h)
        EXPECT_EQ(weights[h], w.cellKinds()[h] == CellKind::Boundary ? 0.5 : 1.0);
    auto plain = sparseGrid("fileTopology=\"" + cubeFile + "\" n=\"5 5 5\" fillWeighted=\"false\"");
    for (double x : test::componentAt<SparseGridTopology>(*plain, "/grid").stiffnessCoefficients())
        EXPECT_EQ(x, 1.0);

    auto byWidth = sparseGrid("fileTopology=\"" + cubeFile + "\" cellWidth=\"0.25\" min=\"0 0 0\" max=\"1 1 1\"");
    const auto& bw = test::componentAt<SparseGridTopology>(*byWidth, "/grid");
    EXPECT_EQ(bw.grid().n, (std::array<Index, 3>{5, 5, 5}));
    EXPECT_EQ(bw.d_n.value(), (std::vector<Index>{5, 5, 5}));
    EXPECT_EQ(bw.hexahedra().size(), 64u);
}

/// The virtual finer levels nest, as SOFA builds them from the finest: a cell
/// is inside exactly when its 8 sub-cells one level finer are, outside when
/// they are, and its coefficient is the mean of theirs.
TEST(SparseGrid, VirtualFinerLevelsNest) {
    auto sim = sparseGrid("fileTopology=\"" + cubeFile +
                          "\" n=\"4 4 4\" min=\"-0.3 -0.3 -0.3\" max=\"1.3 1.3 1.3\" "
                          "nbVirtualFinerLevels=\"2\"");
    const auto& g = test::componentAt<SparseGridTopology>(*sim, "/grid");
    ASSERT_EQ(g.virtualFinerLevels(), 2);
    int inside = 0, boundary = 0, outside = 0; // at the finest level
    for (std::size_t h = 0; h < g.hexahedra().size(); ++h)
        for (int level = 0; level < 2; ++level) {
            const int side = 1 << level;
            for (int i = 0; i < side * side * side; ++i) {
                const std::array<int, 3> cell{i % side, i / side % side, i / (side * side)};
                double lowest = 1, highest = 0, sum = 0;
                for (int c = 0; c < 8; ++c) {
                    const std::array<int, 3> sub{2 * cell[0] + (c & 1), 2 * cell[1] + (c >> 1 & 1),
                                                 2 * cell[2] + (c >> 2)};
                    const double w = g.finerStiffnessCoefficient(h, level + 1, sub);
                    EXPECT_EQ(w, g.finerMassCoefficient(h, level + 1, sub));
                    lowest = std::min(lowest, w), highest = std::max(highest, w);
                    sum += w;
                    if (level == 1)
                        (w == 1 ? inside : w == 0 ? outside : boundary) += 1;
                }
                const double parent = g.finerStiffnessCoefficient(h, level, cell);
                EXPECT_EQ(parent == 1, lowest == 1) << "hexahedron " << h << " level " << level;
                EXPECT_EQ(parent == 0, highest == 0) << "hexahedron " << h << " level " << level;
                EXPECT_EQ(parent, sum / 8) << "hexahedron " << h << " level " << level;
            }
        }
    EXPECT_GT(inside, 0);
    EXPECT_GT(boundary, 0);
    EXPECT_GT(outside, 0); // the grid reaches 0.3 beyond the cube
}

const std::string fallingScene = R"(<Node name="root" gravity="0 -9.81 0" dt="0.01">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <SparseGridTopology name="grid" n="4 4 4" fileTopology=")" +
                                 cubeFile + R"("/>
  <MechanicalObject name="dofs"/>
  <UniformMass totalMass="2"/>
  <MeshSpringForceField name="springs" stiffness="500" damping="1"/>
  FIXED
  <Node name="surface">
    <MeshOBJLoader name="loader" filename=")" +
                                 cubeFile + R"("/>
    <MechanicalObject name="points" src="@loader"/>
    <BarycentricMapping/>
  </Node>
</Node>)";

std::unique_ptr<Simulation> fallingCube(const std::string& fixed) {
    std::string xml = fallingScene;
    xml.replace(xml.find("FIXED"), 5, fixed);
    return test::makeSimulation(xml);
}

// Springs on the grid's edges and cells, a mass on its nodes and the surface
// mapped into its hexahedra, falling freely: a rigid translation stresses no
// spring, so backward Euler gives x_N - x_0 = g dt^2 N (N + 1) / 2 on every
// grid node and every mapped surface point.
TEST(SparseGrid, SpringsMassAndABarycentricSurfaceFallFreely) {
    auto sim = fallingCube("");
    const auto& grid = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    const auto& surface = test::componentAt<MechanicalObject3>(*sim, "/surface/points");
    const std::vector<Vec3> grid0 = grid.d_position.value(), surface0 = surface.d_position.value();
    ASSERT_EQ(surface0.size(), 8u);
    const int steps = 20;
    for (int s = 0; s < steps; ++s)
        sim->step();
    const Vec3 drop = Vec3(0, -9.81, 0) * 0.01 * 0.01 * steps * (steps + 1) / 2;
    for (std::size_t i = 0; i < grid0.size(); ++i)
        EXPECT_LT((grid.d_position.value()[i] - grid0[i] - drop).norm(), 1e-12) << "grid node " << i;
    for (std::size_t i = 0; i < surface0.size(); ++i)
        EXPECT_LT((surface.d_position.value()[i] - surface0[i] - drop).norm(), 1e-12) << "surface point " << i;
}

// The same cube hung by its top layer of grid nodes: it stretches, and each
// mapped surface point stays the trilinear interpolation, in the rest cell
// that held it, of that cell's deformed corners (computed here from the
// axis-aligned rest grid, independently of BarycentricLocator).
TEST(SparseGrid, HangingCubeCarriesItsSurfaceTrilinearly) {
    auto probe = fallingCube("");
    const auto& g = test::componentAt<SparseGridTopology>(*probe, "/grid");
    std::string top;
    for (std::size_t i = 0; i < g.points().size(); ++i)
        if (g.points()[i].y() == g.grid().hi.y())
            top += std::to_string(i) + " ";
    auto sim = fallingCube("<FixedProjectiveConstraint indices=\"" + top + "\"/>");
    const auto& topology = test::componentAt<SparseGridTopology>(*sim, "/grid");
    const auto& grid = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    const auto& surface = test::componentAt<MechanicalObject3>(*sim, "/surface/points");
    const std::vector<Vec3> rest = grid.d_position.value(), surfaceRest = surface.d_position.value();
    for (int s = 0; s < 20; ++s)
        sim->step();
    const std::vector<Vec3>& x = grid.d_position.value();
    double stretch = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        stretch = std::max(stretch, (x[i] - rest[i]).norm());
    EXPECT_GT(stretch, 1e-4); // it moved (0.63 mm measured), and not rigidly (the top is fixed)
    for (std::size_t p = 0; p < surfaceRest.size(); ++p) {
        const Vec3& q = surfaceRest[p];
        bool found = false;
        for (const Hexahedron& h : topology.hexahedra()) {
            const Vec3 lo = rest[h[0]], hi = rest[h[6]];
            if (!((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()))
                continue;
            const Vec3 u = ((q - lo).array() / (hi - lo).array()).matrix();
            const double wx[2] = {1 - u.x(), u.x()}, wy[2] = {1 - u.y(), u.y()}, wz[2] = {1 - u.z(), u.z()};
            static constexpr int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
            Vec3 expected = Vec3::Zero();
            for (int v = 0; v < 8; ++v)
                expected += wx[corner[v][0]] * wy[corner[v][1]] * wz[corner[v][2]] * x[h[v]];
            EXPECT_LT((surface.d_position.value()[p] - expected).norm(), 1e-12) << "surface point " << p;
            found = true;
            break;
        }
        EXPECT_TRUE(found) << "surface point " << p << " is in no hexahedron";
    }
}

} // namespace
} // namespace flexgraph
