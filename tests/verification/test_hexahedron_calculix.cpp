// External reference: CalculiX (ccx) against HexahedronFEMForceField on a
// shared distorted hexahedral mesh, C3D8 elements (trilinear, full 2 x 2 x 2
// integration, the same element), *ELASTIC (isotropic linear elasticity),
// a *STATIC step without NLGEOM: the linear problem.
//
// The problem: a bar 80 x 20 x 20 mm of 16 x 4 x 4 cells (425 nodes, 256
// C3D8), the nodes off the box's edges moved by up to 10 % of a cell within
// their faces or inside (test::hexBox), clamped at x = 0, a dead load of
// 0.02 N along z on the face x = L shared with the bilinear weights of a
// uniform traction, then a tenth of it; E = 1 MPa, nu = 0.3. The tip
// deflects by 3.2e-3 of the length (3.2e-4 at the tenth): small strains and
// rotations.
//
// What is compared: every node's displacement, over the largest.
//   small (linear elasticity, the same discrete model as C3D8): within
//     1e-6 (ccx prints 7 significant digits);
//   large, polar (corotated): within 3e-3 and 3e-4, their difference from
//     linear elasticity being of the order of the rotation, so it must
//     fall tenfold with the load.

#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/Calculix.h"
#include "support/HexBox.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double length = 0.08, width = 0.02, load = 0.02; // m, m, N
constexpr int cellsX = 16, cellsYZ = 4;

struct Problem {
    test::HexBox mesh = test::hexBox(cellsX, cellsYZ, cellsYZ, Vec3(length, width, width), 0.1);
    std::vector<int> clamped = mesh.pointsOn(0, 0), tip = mesh.pointsOn(0, length);
    std::vector<double> tipForce; ///< z force per tip node (N)

    Problem() {
        for (int p : tip) { // grid indices (j, k) of the tip node give its bilinear weight
            const int j = (p / (cellsX + 1)) % (cellsYZ + 1), k = p / ((cellsX + 1) * (cellsYZ + 1));
            const auto weight = [](int s) {
                return s == 0 || s == cellsYZ ? 0.5 : 1.0;
            };
            tipForce.push_back(load * weight(j) * weight(k) / (cellsYZ * cellsYZ));
        }
    }
};

std::string calculixInput(const Problem& p) {
    std::ostringstream s;
    s << "*HEADING\nflexgraph comparison: linear C3D8 cantilever under a small tip load\n*NODE, NSET=Nall\n";
    for (std::size_t n = 0; n < p.mesh.points.size(); ++n) {
        const Vec3& x = p.mesh.points[n];
        s << n + 1 << ", " << test::ccxNumber(x.x()) << ", " << test::ccxNumber(x.y()) << ", " << test::ccxNumber(x.z())
          << '\n';
    }
    s << "*ELEMENT, TYPE=C3D8, ELSET=Eall\n";
    for (std::size_t e = 0; e < p.mesh.hexahedra.size(); ++e) {
        s << e + 1;
        for (int n : p.mesh.hexahedra[e])
            s << ", " << n + 1;
        s << '\n';
    }
    s << "*NSET, NSET=Nclamp\n";
    for (std::size_t k = 0; k < p.clamped.size(); ++k)
        s << p.clamped[k] + 1 << (k % 8 == 7 || k + 1 == p.clamped.size() ? "\n" : ", ");
    s << "*MATERIAL, NAME=Solid\n*ELASTIC\n1e6, 0.3\n*SOLID SECTION, ELSET=Eall, MATERIAL=Solid\n"
      << "*STEP\n*STATIC\n*BOUNDARY\nNclamp, 1, 3\n*CLOAD\n";
    for (std::size_t k = 0; k < p.tip.size(); ++k)
        s << p.tip[k] + 1 << ", 3, " << test::ccxNumber(p.tipForce[k]) << '\n';
    s << "*NODE PRINT, NSET=Nall\nU\n*END STEP\n";
    return s.str();
}

std::string flexgraphScene(const Problem& p, const std::string& method, double scale) {
    std::ostringstream clamped, tip, forces;
    forces.precision(17);
    for (int i : p.clamped)
        clamped << i << ' ';
    for (std::size_t k = 0; k < p.tip.size(); ++k) {
        tip << p.tip[k] << ' ';
        forces << "0 0 " << scale * p.tipForce[k] << "  ";
    }
    return R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="20" absoluteResidualStoppingThreshold="1e-14"
                       relativeInitialStoppingThreshold="1e-12"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           p.mesh.positionText() + R"(" hexahedra=")" + p.mesh.hexahedraText() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceField name="fem" method=")" +
           method + R"(" youngModulus="1e6" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices=")" +
           clamped.str() + R"("/>
  <ConstantForceField indices=")" +
           tip.str() + R"(" forces=")" + forces.str() + R"("/>
</Node>)";
}

TEST(HexahedronCalculix, LinearC3D8CantileverMatches) {
    FLEXGRAPH_SKIP_UNLESS_CALCULIX();
    const Problem p;
    const std::vector<Vec3> reference = test::runCalculix(calculixInput(p), p.mesh.points.size()).displacements;
    double largest = 0;
    for (const Vec3& u : reference)
        largest = std::max(largest, u.norm());
    std::printf("ccx: max |u| %.6e m (%.2e of the length)\n", largest, largest / length);
    // The linear reference scales with the load; the corotated models' difference from it, with its square.
    for (const char* method : {"small", "large", "polar"}) {
        double relative[2] = {0, 0};
        for (int level = 0; level < 2; ++level) {
            const double scale = level == 0 ? 1.0 : 0.1;
            auto sim = test::makeSimulation(flexgraphScene(p, method, scale));
            sim->step();
            const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
            double worst = 0;
            for (std::size_t n = 0; n < x.size(); ++n)
                worst = std::max(worst, (x[n] - p.mesh.points[n] - scale * reference[n]).norm());
            relative[level] = worst / (scale * largest);
            std::printf("%s, load %g N: max |u - u_ccx| / max |u_ccx| = %.3e (%ld Newton iterations)\n", method,
                        scale * load, relative[level], sim->statistics().newtonIterations);
        }
        if (std::string(method) == "small") {
            EXPECT_LT(relative[0], 1e-6);
            EXPECT_LT(relative[1], 1e-6);
        } else {
            EXPECT_LT(relative[0], 3e-3) << method;
            EXPECT_LT(relative[1], 3e-4) << method;
            EXPECT_NEAR(relative[1] / relative[0], 0.1, 0.02) << method;
        }
    }
    EXPECT_GT(largest, 1e-5 * length); // the load does something
}

} // namespace
} // namespace flexgraph
