// How far flexgraph's static equilibria are from SOFA's, method by method,
// on the cantilever of support/TetCantilever.h (n = 20, 1920 tetrahedra).
//
// SOFA's force laws are written out here from their definition in SOFA's
// TetrahedronFEMForceField and FastTetrahedralCorotationalForceField: per
// element f = R K (R^T x - X), i.e. nodal forces of the stress
// R sigma(sym(R^T F - I)) with sigma Hooke's law, and R
//   small          I;
//   polar          polar(Ds) polar(Dm)^T (the polar rotation of the edge matrix);
//   large          G(Ds)^T G(Dm), G the Gram-Schmidt frame of edges 1 and 2 (rows);
//   Fast polar     polar(F).
// SOFA's equilibrium f_S(x) + f_ext = 0 is solved from flexgraph's
// equilibrium of the same method by the chord iteration x += K^-1 (f_S(x) +
// f_ext), K flexgraph's stiffness there (its fixed point is SOFA's
// equilibrium; it converges because K is SOFA's Jacobian to first order).
// Measured: max |x_SOFA - x_flexgraph| over the nodes, relative to the largest
// displacement (docs/verification.md). small and Fast's polar are the same
// equations (round-off); TetrahedronFEMForceField's polar and large differ at
// second order in the strain.

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "components/fem/material/SmallStrainElastic.h"
#include "framework/linalg/MatrixAccumulator.h"

#include "support/TetCantilever.h"

namespace flexgraph {
namespace {

using test::Cantilever;

enum class SofaRotation { Identity, EdgePolar, GramSchmidt, Polar };

Mat3 polarRotation(const Mat3& A) {
    const Eigen::JacobiSVD<Mat3> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    return svd.matrixU() * svd.matrixV().transpose(); // det A > 0 here: a rotation
}

Mat3 gramSchmidt(const Mat3& edges) {
    const Vec3 x = edges.col(0).normalized();
    const Vec3 z = x.cross(edges.col(1)).normalized();
    Mat3 r;
    r.row(0) = x, r.row(1) = z.cross(x), r.row(2) = z;
    return r;
}

/// SOFA's internal forces f_S(x) of every element, added to f (3 per node).
void addSofaForces(const Cantilever& bar, SofaRotation rotation, const Eigen::VectorXd& x, Eigen::VectorXd& f) {
    const double mu = test::young / (2 * (1 + test::poisson));
    const double lambda = test::young * test::poisson / ((1 + test::poisson) * (1 - 2 * test::poisson));
    const fem::SmallStrainElastic hooke{mu, lambda};
    for (const auto& t : bar.mesh.tetrahedra) {
        Mat3 dm, ds;
        for (int a = 0; a < 3; ++a) {
            dm.col(a) = bar.mesh.points[t[a + 1]] - bar.mesh.points[t[0]];
            ds.col(a) = x.segment<3>(3 * t[a + 1]) - x.segment<3>(3 * t[0]);
        }
        const Mat3 dmInverse = dm.inverse(), F = ds * dmInverse;
        Mat3 R = Mat3::Identity();
        if (rotation == SofaRotation::EdgePolar)
            R = polarRotation(ds) * polarRotation(dm).transpose();
        else if (rotation == SofaRotation::GramSchmidt)
            R = gramSchmidt(ds).transpose() * gramSchmidt(dm);
        else if (rotation == SofaRotation::Polar)
            R = polarRotation(F);
        const Mat3 h = -(dm.determinant() / 6) * R * hooke.stress(R.transpose() * F) * dmInverse.transpose();
        for (int a = 0; a < 3; ++a) {
            f.segment<3>(3 * t[a + 1]) += h.col(a);
            f.segment<3>(3 * t[0]) -= h.col(a);
        }
    }
}

struct Gap {
    double relative = 0; ///< max |x_SOFA - x_flexgraph| / max |u|
    double residual = 0; ///< max |f_S + f_ext| at flexgraph's equilibrium (N)
    int iterations = 0;
};

Gap sofaEquilibriumGap(const Cantilever& bar, const std::string& method, SofaRotation rotation, double load) {
    auto sim = test::makeSimulation(bar.scene(method, load));
    sim->step();
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const int n = system.dofCount();
    std::vector<int> free;
    for (int d = 0; d < n; ++d)
        if (system.dofMap().isFree(d))
            free.push_back(d);
    DenseAccumulator stiffness(n);
    system.addStiffness(q, stiffness, 1.0);
    Eigen::MatrixXd k(free.size(), free.size());
    for (std::size_t r = 0; r < free.size(); ++r)
        for (std::size_t c = 0; c < free.size(); ++c)
            k(r, c) = stiffness.matrix(free[r], free[c]);
    const Eigen::LLT<Eigen::MatrixXd> chord(k);
    Eigen::VectorXd external = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < bar.tip.size(); ++i)
        external[3 * bar.tip[i] + 2] = load * bar.tipWeight[i];
    const Eigen::VectorXd ours = Eigen::Map<const Eigen::VectorXd>(q.q.data(), n);
    Eigen::VectorXd x = ours;
    double largest = 0;
    for (std::size_t p = 0; p < bar.mesh.points.size(); ++p)
        largest = std::max(largest, (ours.segment<3>(3 * p) - bar.mesh.points[p]).norm());
    Gap gap;
    for (; gap.iterations < 100; ++gap.iterations) {
        Eigen::VectorXd residual = external;
        addSofaForces(bar, rotation, x, residual);
        Eigen::VectorXd r(free.size());
        for (std::size_t i = 0; i < free.size(); ++i)
            r[i] = residual[free[i]];
        if (gap.iterations == 0)
            gap.residual = r.lpNorm<Eigen::Infinity>();
        const Eigen::VectorXd step = chord.solve(r);
        for (std::size_t i = 0; i < free.size(); ++i)
            x[free[i]] += step[i];
        if (step.lpNorm<Eigen::Infinity>() < 1e-13 * largest)
            break;
    }
    for (std::size_t p = 0; p < bar.mesh.points.size(); ++p)
        gap.relative = std::max(gap.relative, (x.segment<3>(3 * p) - ours.segment<3>(3 * p)).norm() / largest);
    return gap;
}

TEST(LinearTetrahedronSofaStatics, EquilibriaAgainstSofasForceLaws) {
    const Cantilever bar(20);
    struct Case {
        const char* method;
        SofaRotation rotation;
        const char* sofa;
        double bound; ///< on the relative gap at the larger load
    };
    // flexgraph's Newton stops when the energy's decrement reaches its round-off: residuals ~1e-8 N, 1e-7 of the
    // displacement at the larger load; the same equations agree to that.
    const Case cases[] = {{"small", SofaRotation::Identity, "small", 1e-10},
                          {"polar", SofaRotation::Polar, "FastTetrahedralCorotational polar", 1e-6},
                          {"polar", SofaRotation::EdgePolar, "TetrahedronFEM polar", 2e-2},
                          {"large", SofaRotation::GramSchmidt, "TetrahedronFEM large", 1e-2}};
    for (const Case& c : cases) {
        std::vector<double> gaps;
        for (double load : {0.025, 0.25}) { // N: tip deflection 0.007 L and 0.068 L
            const Gap g = sofaEquilibriumGap(bar, c.method, c.rotation, load);
            std::printf("flexgraph %s vs SOFA %s, P = %.3g N: SOFA's residual at flexgraph's equilibrium %.3e N; "
                        "max |x_SOFA - x| / max |u| = %.3e (%d chord iterations)\n",
                        c.method, c.sofa, load, g.residual, g.relative, g.iterations);
            EXPECT_LT(g.iterations, 100) << c.sofa;
            gaps.push_back(g.relative);
        }
        EXPECT_LT(gaps[1], c.bound) << c.sofa;
        if (c.bound > 1e-3) { // a second-order difference: the relative gap grows with the load (x10 here)
            EXPECT_GT(gaps[1], 5 * gaps[0]) << c.sofa;
        }
    }
}

} // namespace
} // namespace flexgraph
