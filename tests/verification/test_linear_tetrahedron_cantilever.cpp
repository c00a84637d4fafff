// A cantilever of TetrahedronFEMForceField elements against two references.
//
// The bar: L x h x h = 100 x 10 x 10 mm, E = 10 MPa, nu = 0.3, clamped at
// x = 0 (every DOF of the face's nodes), a tip load P along z on the face
// x = L shared by its nodes with the bilinear weights of a uniform traction.
// Meshes: TetBox (support/TetBox.h), n x n/5 x n/5 cubes of six tetrahedra.
//
// 1. Beam theory at small load (P = 2.5e-4 N, tip deflection / L ~ 1e-4),
//    method small and polar: the mean tip deflection against Timoshenko's
//    P L^3 / (3 E I) + P L / (k G A) (Cowper's k = 10 (1 + nu) / (12 + 11 nu)),
//    with meshes n = 10, 20, 40 (and 80 with FLEXGRAPH_LONG_CANTILEVER=1).
//    Linear tetrahedra are too stiff in bending (shear locking): the errors
//    are -65, -33, -12 (and -3.8) %, so the test checks the error falls with
//    each refinement at a rate nearing second order (ratio > 2.5), and the
//    finest mesh within 15 % (5 % at n = 80); docs/verification.md has the table.
// 2. CalculiX on the n = 20 mesh, C3D4 elements:
//    small  against ccx's linear *ELASTIC without NLGEOM: the same linear
//           system, so every node's displacement agrees to what ccx prints
//           (seven significant digits: within 1e-6 of the largest);
//    polar, svd  against ccx with NLGEOM (St Venant-Kirchhoff: S = C : E, not
//           the corotated law) at P = 0.25 N (tip deflection ~ 0.1 L, large
//           rotations, strains ~ 1e-3): the two materials differ at second
//           order in the strain, so within 0.2 % of the largest displacement
//           (and 20 times closer than the linear small method).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/Calculix.h"
#include "support/TestScene.h"
#include "support/TetBox.h"
#include "support/TetCantilever.h"

namespace flexgraph {
namespace {

using test::Cantilever;
using test::depth;
using test::length;
using test::poisson;
using test::young;

double timoshenkoDeflection(double load) {
    const double inertia = std::pow(depth, 4) / 12, area = depth * depth;
    const double shear = young / (2 * (1 + poisson)), k = 10 * (1 + poisson) / (12 + 11 * poisson);
    return load * std::pow(length, 3) / (3 * young * inertia) + load * length / (k * shear * area);
}

TEST(LinearTetrahedronCantilever, ConvergesToTimoshenkoAtSmallLoad) {
    constexpr double load = 2.5e-4; // N
    const double reference = timoshenkoDeflection(load);
    const double bernoulli = load * std::pow(length, 3) / (3 * young * std::pow(depth, 4) / 12);
    std::printf("Timoshenko tip deflection %.6e m (Euler-Bernoulli %.6e m)\n", reference, bernoulli);
    std::vector<int> meshes = {10, 20, 40};
    if (const char* e = std::getenv("FLEXGRAPH_LONG_CANTILEVER"); e != nullptr && std::string(e) == "1")
        meshes.push_back(80); // 122880 tetrahedra, about a minute per method
    std::vector<double> smallTips;
    for (const std::string method : {"small", "polar"}) {
        std::vector<double> errors;
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            const Cantilever bar(meshes[m]);
            const Cantilever::Solution s = bar.solve(method, load);
            const double tip = bar.meanTipDeflection(s.u);
            errors.push_back(tip / reference - 1);
            std::printf("%s n=%d (%zu tetrahedra): tip %.6e m, error %+.4f %%, %ld Newton iterations\n", method.c_str(),
                        meshes[m], bar.mesh.tetrahedra.size(), tip, 100 * errors.back(), s.newtonIterations);
            if (method == "small")
                smallTips.push_back(tip);
            else // at this load the corotated bar is the linear one to ~1e-4 (its rotations are ~1e-4)
                EXPECT_NEAR(tip, smallTips[m], 1e-3 * smallTips[m]);
            if (m > 0) {
                EXPECT_LT(std::abs(errors[m]), std::abs(errors[m - 1])) << method << " n=" << meshes[m];
            }
        }
        // Too stiff (locking), converging: the error ratio of the last two meshes nears 4 (second order).
        const std::size_t last = errors.size() - 1;
        std::printf("%s: error ratio of the last two meshes %.2f\n", method.c_str(), errors[last - 1] / errors[last]);
        EXPECT_LT(errors[last], 0.0);
        EXPECT_GT(errors[last - 1] / errors[last], 2.5);
        EXPECT_LT(std::abs(errors[last]), meshes.back() == 80 ? 0.05 : 0.15);
    }
}

struct Comparison {
    double largest = 0, worst = 0;
};

Comparison compare(const std::vector<Vec3>& u, const std::vector<Vec3>& reference) {
    Comparison c;
    for (std::size_t n = 0; n < u.size(); ++n) {
        c.largest = std::max(c.largest, reference[n].norm());
        c.worst = std::max(c.worst, (u[n] - reference[n]).norm());
    }
    return c;
}

TEST(LinearTetrahedronCantilever, SmallMatchesLinearCalculix) {
    FLEXGRAPH_SKIP_UNLESS_CALCULIX();
    const Cantilever bar(20);
    constexpr double load = 2.5e-4;
    const test::CalculixResult ccx = test::runCalculix(bar.calculixInput(load, false), bar.mesh.points.size());
    const Cantilever::Solution s = bar.solve("small", load);
    const Comparison c = compare(s.u, ccx.displacements);
    std::printf("small vs ccx linear: max |u_ccx| %.6e m, max |u - u_ccx| %.3e m, relative %.3e; tip %.6e vs "
                "%.6e m; flexgraph %ld Newton iterations\n",
                c.largest, c.worst, c.worst / c.largest, bar.meanTipDeflection(s.u),
                bar.meanTipDeflection(ccx.displacements), s.newtonIterations);
    EXPECT_LT(c.worst / c.largest, 1e-6);
}

TEST(LinearTetrahedronCantilever, CorotatedMatchesNonlinearCalculixAtModerateLoad) {
    FLEXGRAPH_SKIP_UNLESS_CALCULIX();
    const Cantilever bar(20);
    constexpr double load = 0.25; // N: tip deflection ~ 0.1 L
    const test::CalculixResult ccx = test::runCalculix(bar.calculixInput(load, true), bar.mesh.points.size());
    std::printf("ccx NLGEOM: %d increments, %d iterations\n", ccx.increments, ccx.iterations);
    const std::vector<Vec3> linear = bar.solve("small", load).u;
    for (const std::string method : {"polar", "svd"}) {
        const Cantilever::Solution s = bar.solve(method, load);
        const Comparison c = compare(s.u, ccx.displacements);
        const Comparison l = compare(linear, ccx.displacements);
        std::printf("%s vs ccx NLGEOM: max |u_ccx| %.6e m (%.3f L), max |u - u_ccx| relative %.3e (small: %.3e); "
                    "%ld Newton iterations\n",
                    method.c_str(), c.largest, c.largest / length, c.worst / c.largest, l.worst / l.largest,
                    s.newtonIterations);
        EXPECT_GT(c.largest, 0.05 * length); // a large deflection
        EXPECT_LT(c.worst / c.largest, 2e-3);
        EXPECT_LT(c.worst, 0.2 * l.worst); // much closer than the linear model: the rotations are large
    }
}

} // namespace
} // namespace flexgraph
