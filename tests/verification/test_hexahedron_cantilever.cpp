// A cantilever of HexahedronFEMForceField hexahedra under a tip load, against
// linear beam theory at small load (the deflection is 1e-4 of the length):
// Timoshenko's tip deflection
//   delta = P L^3 / (3 E I) + P L / (kappa G A),  kappa = 10 (1 + nu) / (12 + 11 nu)
// (Cowper's shear coefficient of a rectangle). The bar is 1 x 0.1 x 0.1 m on
// a RegularGridTopology, clamped (all three directions) at x = 0, loaded by P
// along -y on its tip face with the bilinear weights of a uniform traction.
// Fully integrated trilinear hexahedra lock in bending (parasitic shear), so
// the coarse meshes are too stiff; the error must fall with refinement and
// stay within 2 % on 80 x 8 x 8 cells; Richardson's extrapolation of the
// three finest must be within 1 % of Timoshenko. All three methods agree at this load
// to 1e-4 (the corotated ones are linear elasticity to first order).
// A second case loads the bar 2000 times more (tip deflection about 0.2 L)
// and counts the Newton iterations the exact Hessian gives large and polar.

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double length = 1.0, side = 0.1;                 // m
constexpr double youngModulus = 1e7, poissonRatio = 0.3;   // Pa, -
constexpr double smallLoad = 0.025;                        // N: delta ~ 1e-4 m
constexpr double inertia = side * side * side * side / 12; // m^4

double timoshenko(double load) {
    const double shearModulus = youngModulus / (2 * (1 + poissonRatio));
    const double kappa = 10 * (1 + poissonRatio) / (12 + 11 * poissonRatio);
    return load * length * length * length / (3 * youngModulus * inertia) +
           load * length / (kappa * shearModulus * side * side);
}

struct Result {
    double tipDeflection = 0; ///< mean -u_y of the tip face (m)
    long newtonIterations = 0;
};

Result solve(int cellsX, int cellsYZ, const std::string& method, double load) {
    const int nx = cellsX + 1, n = cellsYZ + 1;
    const auto node = [&](int i, int j, int k) {
        return i + nx * (j + n * k);
    };
    std::ostringstream clamped, tip, forces;
    forces.precision(17);
    std::vector<int> tipNodes;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) {
            clamped << node(0, j, k) << ' ';
            tip << node(cellsX, j, k) << ' ';
            tipNodes.push_back(node(cellsX, j, k));
            const auto weight = [&](int s) {
                return s == 0 || s == cellsYZ ? 0.5 : 1.0;
            };
            forces << "0 " << -load * weight(j) * weight(k) / (cellsYZ * cellsYZ) << " 0  ";
        }
    std::ostringstream s;
    s << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="50" absoluteResidualStoppingThreshold="1e-12"
                       relativeInitialStoppingThreshold="1e-11"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n=")"
      << nx << ' ' << n << ' ' << n << R"(" min="0 0 0" max="1 0.1 0.1"/>
  <MechanicalObject name="dofs"/>
  <HexahedronFEMForceField name="fem" method=")"
      << method << R"(" youngModulus="1e7" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices=")"
      << clamped.str() << R"("/>
  <ConstantForceField indices=")"
      << tip.str() << R"(" forces=")" << forces.str() << R"("/>
</Node>)";
    auto sim = test::makeSimulation(s.str());
    const std::vector<Vec3> x0 = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    Result r;
    for (int p : tipNodes)
        r.tipDeflection += (x0[p].y() - x[p].y()) / static_cast<double>(tipNodes.size());
    r.newtonIterations = sim->statistics().newtonIterations;
    return r;
}

TEST(HexahedronCantilever, SmallLoadConvergesToTimoshenko) {
    const double reference = timoshenko(smallLoad);
    std::printf("Timoshenko tip deflection %.6e m (Euler-Bernoulli %.6e m)\n", reference,
                smallLoad * length * length * length / (3 * youngModulus * inertia));
    double previousError = 1;
    std::vector<double> deflections;
    for (const auto& [cellsX, cellsYZ] : {std::pair{10, 1}, std::pair{20, 2}, std::pair{40, 4}, std::pair{80, 8}}) {
        const Result small = solve(cellsX, cellsYZ, "small", smallLoad);
        const double error = std::abs(small.tipDeflection / reference - 1);
        std::printf("%d x %d x %d cells: small %.6e m (error %.3f %%, %ld Newton iterations)", cellsX, cellsYZ, cellsYZ,
                    small.tipDeflection, 100 * error, small.newtonIterations);
        for (const char* method : {"large", "polar"}) {
            if (cellsX > 40)
                break; // the finest mesh checks the convergence of the linear model only
            const Result r = solve(cellsX, cellsYZ, method, smallLoad);
            std::printf(", %s %.6e m (%ld)", method, r.tipDeflection, r.newtonIterations);
            EXPECT_NEAR(r.tipDeflection / small.tipDeflection, 1, 1e-4) << method;
        }
        std::printf("\n");
        EXPECT_LT(error, previousError); // refinement reduces the locking error
        previousError = error;
        deflections.push_back(small.tipDeflection);
    }
    EXPECT_LT(previousError, 0.02);
    // Richardson's extrapolation from the three finest meshes, at their observed order.
    const double d1 = deflections[1], d2 = deflections[2], d3 = deflections[3];
    const double ratio = (d2 - d1) / (d3 - d2), limit = d3 + (d3 - d2) / (ratio - 1);
    std::printf("observed order %.2f, extrapolated %.6e m: %.3f %% from Timoshenko\n", std::log2(ratio), limit,
                100 * (limit / reference - 1));
    EXPECT_NEAR(limit / reference, 1, 0.01); // what remains: the fully clamped root's 3-D stiffening
}

TEST(HexahedronCantilever, LargeDeflectionNewtonIterations) {
    const double load = 2000 * smallLoad;
    for (const char* method : {"large", "polar"}) {
        const Result r = solve(20, 2, method, load);
        std::printf("%s, 20 x 2 x 2 cells, P = %g N: tip deflection %.5f m (linear theory %.5f m), %ld Newton "
                    "iterations\n",
                    method, load, r.tipDeflection, timoshenko(load), r.newtonIterations);
        EXPECT_LT(r.newtonIterations, 20) << method;
        // Rotating the tip shortens its lever arm: below the linear prediction.
        EXPECT_GT(r.tipDeflection, 0.1 * length);
        EXPECT_LT(r.tipDeflection, timoshenko(load));
    }
}

/// scenes/examples/hexahedron_bar.xml: after 2 s of backward Euler the bar
/// rests on the static solution of the same scene (its solver swapped for
/// StaticSolver), and the program runs it.
TEST(HexahedronCantilever, ExampleBarSettlesOnItsStaticSag) {
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/hexahedron_bar.xml";
    const std::string xml = test::readFile(file);
    const std::string dynamicSolver =
        R"(<EulerImplicitSolver name="solver" rayleighStiffness="0.1" rayleighMass="0.1"/>)";
    ASSERT_NE(xml.find(dynamicSolver), std::string::npos);
    std::string staticXml = xml;
    staticXml.replace(staticXml.find(dynamicSolver), dynamicSolver.size(), R"(<StaticSolver name="solver"/>)");

    auto dynamic = test::makeSimulation(xml, file);
    const std::vector<Vec3> x0 = test::componentAt<MechanicalObject3>(*dynamic, "/bar/dofs").d_position.value();
    for (int step = 0; step < 200; ++step)
        dynamic->step();
    auto statics = test::makeSimulation(staticXml, file);
    statics->step();
    const auto& x = test::componentAt<MechanicalObject3>(*dynamic, "/bar/dofs").d_position.value();
    const auto& xs = test::componentAt<MechanicalObject3>(*statics, "/bar/dofs").d_position.value();
    double clampedMove = 0, worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x0[i].z() == 0)
            clampedMove = std::max(clampedMove, (x[i] - x0[i]).norm());
        worst = std::max(worst, (x[i] - xs[i]).norm());
    }
    const double sag = x0.back().y() - xs.back().y();
    std::printf("static tip sag %.5f m (%ld Newton iterations); dynamic after 2 s within %.2e m of it\n", sag,
                statics->statistics().newtonIterations, worst);
    EXPECT_EQ(clampedMove, 0.0);
    EXPECT_GT(sag, 0.02);
    EXPECT_LT(worst, 1e-6 * sag);

    const std::string out = test::temporaryFolder("hexahedron-bar");
    const test::CommandResult r = test::runFlexgraph("run '" + file + "' --quiet --output '" + out + "'");
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

} // namespace
} // namespace flexgraph
