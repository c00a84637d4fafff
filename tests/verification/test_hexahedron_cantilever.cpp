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

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "components/fem/CorotatedHexahedron.h"
#include "components/state/MechanicalObject.h"

#include "support/CantileverBar.h"
#include "support/HexBox.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using test::cantilever::inertia;
using test::cantilever::length;
using test::cantilever::poissonRatio;
using test::cantilever::Result;
using test::cantilever::side;
using test::cantilever::smallLoad;
using test::cantilever::timoshenko;
using test::cantilever::youngModulus;

/// The bar of HexahedronFEMForceField elements with `method`.
Result solve(int cellsX, int cellsYZ, const std::string& method, double load) {
    return test::cantilever::solve(cellsX, cellsYZ,
                                   R"(<HexahedronFEMForceField name="fem" method=")" + method +
                                       R"(" youngModulus="1e7" poissonRatio="0.3"/>)",
                                   load);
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

/// The equilibrium of SOFA's force model on the same bar: sum_e -Q K u + P = 0,
/// solved as SOFA's static solver does, with SOFA's stiffness Q K Q^T (not the
/// force's derivative, so the iteration converges linearly), from x.
std::vector<Vec3> sofaEquilibrium(int cellsX, int cellsYZ, const std::string& method, double load, std::vector<Vec3> x,
                                  int& iterations) {
    const test::HexBox mesh = test::hexBox(cellsX, cellsYZ, cellsYZ, Vec3(length, side, side));
    const auto kind = method == "large" ? fem::hex::HexahedronMethod::Large : fem::hex::HexahedronMethod::Polar;
    std::vector<fem::hex::CorotatedHexahedron> elements;
    for (const auto& h : mesh.hexahedra) {
        fem::hex::Nodes rest;
        for (int a = 0; a < 8; ++a)
            rest.col(a) = mesh.points[static_cast<std::size_t>(h[a])];
        elements.emplace_back(kind, rest, youngModulus, poissonRatio);
    }
    const int n = static_cast<int>(mesh.points.size());
    Eigen::VectorXd external = Eigen::VectorXd::Zero(3 * n);
    for (int p : mesh.pointsOn(0, length)) {
        const int j = (p / (cellsX + 1)) % (cellsYZ + 1), k = p / ((cellsX + 1) * (cellsYZ + 1));
        const auto weight = [&](int s) {
            return s == 0 || s == cellsYZ ? 0.5 : 1.0;
        };
        external[3 * p + 1] = -load * weight(j) * weight(k) / (cellsYZ * cellsYZ);
    }
    std::vector<bool> fixed(static_cast<std::size_t>(n), false);
    for (int p : mesh.pointsOn(0, 0))
        fixed[static_cast<std::size_t>(p)] = true;
    for (iterations = 0; iterations < 200; ++iterations) {
        Eigen::VectorXd residual = external;
        std::vector<Eigen::Triplet<double>> entries;
        for (std::size_t e = 0; e < elements.size(); ++e) {
            fem::hex::Nodes corners;
            for (int a = 0; a < 8; ++a)
                corners.col(a) = x[static_cast<std::size_t>(mesh.hexahedra[e][a])];
            const fem::hex::Vec24 f = elements[e].sofaForce(corners);
            const Mat3 q = elements[e].rotation(corners);
            for (int a = 0; a < 8; ++a) {
                const int pa = mesh.hexahedra[e][a];
                residual.segment<3>(3 * pa) += f.segment<3>(3 * a);
                for (int b = 0; b < 8; ++b) {
                    const Mat3 block = q * elements[e].stiffness().block<3, 3>(3 * a, 3 * b) * q.transpose();
                    for (int r = 0; r < 3; ++r)
                        for (int c = 0; c < 3; ++c)
                            entries.emplace_back(3 * pa + r, 3 * mesh.hexahedra[e][b] + c, block(r, c));
                }
            }
        }
        for (int p = 0; p < n; ++p)
            if (fixed[static_cast<std::size_t>(p)])
                for (int r = 0; r < 3; ++r) {
                    residual[3 * p + r] = 0;
                    entries.emplace_back(3 * p + r, 3 * p + r, 1e3 * youngModulus); // decoupled below
                }
        if (residual.cwiseAbs().maxCoeff() < 1e-10 * load)
            break;
        Eigen::SparseMatrix<double> k(3 * n, 3 * n);
        k.setFromTriplets(entries.begin(), entries.end());
        for (int p = 0; p < n; ++p) // fixed rows and columns: identity-like, no coupling
            if (fixed[static_cast<std::size_t>(p)])
                for (int r = 0; r < 3; ++r) {
                    k.row(3 * p + r) *= 0;
                    k.col(3 * p + r) *= 0;
                    k.coeffRef(3 * p + r, 3 * p + r) = 1;
                }
        const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
        const Eigen::VectorXd dx = solver.solve(residual);
        for (int p = 0; p < n; ++p)
            x[static_cast<std::size_t>(p)] += dx.segment<3>(3 * p);
        if (dx.cwiseAbs().maxCoeff() < 1e-14 * length) // converged to round-off
            break;
    }
    return x;
}

/// How far flexgraph's equilibrium (the energy's) is from SOFA's force
/// model's: the forces differ by O(|u|^2), so the equilibria's relative
/// difference falls with the square of the deflection.
TEST(HexahedronCantilever, EquilibriumAgainstSofasForceModel) {
    for (const char* method : {"large", "polar"})
        for (const double load : {smallLoad, 200 * smallLoad, 2000 * smallLoad}) {
            const Result ours = solve(20, 2, method, load);
            int iterations = 0;
            const std::vector<Vec3> sofa = sofaEquilibrium(20, 2, method, load, ours.positions, iterations);
            const test::HexBox mesh = test::hexBox(20, 2, 2, Vec3(length, side, side));
            double largest = 0, difference = 0;
            for (std::size_t p = 0; p < sofa.size(); ++p) {
                largest = std::max(largest, (sofa[p] - mesh.points[p]).norm());
                difference = std::max(difference, (sofa[p] - ours.positions[p]).norm());
            }
            std::printf("%s, P = %g N: max |u| %.4e m, max |x - x_SOFA| / max |u| = %.3e (SOFA model: %d "
                        "iterations)\n",
                        method, load, largest, difference / largest, iterations);
            EXPECT_LT(iterations, 200) << method << " " << load;
            // Quadratic in the deflection (relative), down to the solvers' round-off.
            EXPECT_LT(difference / largest, 0.01 * std::pow(largest / length, 2) + 1e-8) << method << " " << load;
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
