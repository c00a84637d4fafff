#pragma once
/// The 5-node pyramid (SOFA's Pyramid order): nodes 0 1 2 3 the quadrilateral
/// base, 4 the apex. On the reference pyramid with base [-1, 1]^2 at zeta = 0
/// and apex (0, 0, 1), base node i at (xi_i, eta_i) = (-1,-1), (1,-1), (1,1),
/// (-1,1), the shape functions are the rational ones of Bedrosian (1992,
/// "Shape functions and integration formulas for three-dimensional finite
/// element analysis", IJNME 35, 95-108):
///   N_i = (1 - zeta + xi_i xi)(1 - zeta + eta_i eta) / (4 (1 - zeta)),
///   N_4 = zeta,
/// which sum to 1 and reproduce xi, eta, zeta, so the element passes the
/// patch test. In collapsed coordinates (Duffy 1982, "Quadrature over a
/// pyramid or cube of integrands with a singularity at a vertex", SIAM J.
/// Numer. Anal. 19, 1260-1262) xi = a (1 - c), eta = b (1 - c), zeta = c with
/// (a, b, c) in [-1, 1]^2 x [0, 1], N_i = (1 - c)(1 + xi_i a)(1 + eta_i b)/4,
/// the gradients dN/dxi are polynomials in (a, b), and the volume element is
/// (1 - c)^2 da db dc. The quadrature is Duffy's collapsed product: 2-point
/// Gauss in a and b, 3-point Gauss-Legendre on [0, 1] in c, weights times
/// (1 - c)^2: 12 points, exact for rho N_a N_b with a linearly interpolated
/// density (degree 3 in a, b; 5 in c with the weight) and for the stiffness
/// of a pyramid with a parallelogram base.

#include <array>
#include <span>

#include <Eigen/Core>

#include "components/fem/element/QuadraturePoint.h"

namespace flexgraph::fem::element {

struct LinearPyramidShape {
    static constexpr int nodes = 5;
    static constexpr const char* name = "Pyramid";
    static constexpr const char* plural = "pyramids";
    using Values = Eigen::Matrix<double, nodes, 1>;
    using Gradients = Eigen::Matrix<double, nodes, 3>;

    static constexpr std::array<double, 4> baseXi{-1, 1, 1, -1};
    static constexpr std::array<double, 4> baseEta{-1, -1, 1, 1};

    /// Defined below the apex (zeta < 1).
    static Values values(const Vec3& xi) {
        const double s = 1 - xi.z(), a = xi.x() / s, b = xi.y() / s;
        Values n;
        for (int i = 0; i < 4; ++i)
            n[i] = s * (1 + baseXi[i] * a) * (1 + baseEta[i] * b) / 4;
        n[4] = xi.z();
        return n;
    }

    static Gradients gradients(const Vec3& xi) {
        const double s = 1 - xi.z(), a = xi.x() / s, b = xi.y() / s;
        Gradients g;
        for (int i = 0; i < 4; ++i) {
            g(i, 0) = baseXi[i] * (1 + baseEta[i] * b) / 4;
            g(i, 1) = baseEta[i] * (1 + baseXi[i] * a) / 4;
            g(i, 2) = (-1 + baseXi[i] * baseEta[i] * a * b) / 4;
        }
        g.row(4) << 0, 0, 1;
        return g;
    }

    static std::span<const QuadraturePoint> quadrature() {
        static const std::array<QuadraturePoint, 12> rule = [] {
            using C = GaussLegendre3OnUnitInterval;
            std::array<QuadraturePoint, 12> r;
            int q = 0;
            for (int k = 0; k < 3; ++k) {
                const double c = C::nodes[k], s = 1 - c;
                for (double b : gaussLegendre2())
                    for (double a : gaussLegendre2())
                        r[q++] = {Vec3(a * s, b * s, c), C::weights[k] * s * s};
            }
            return r;
        }();
        return rule;
    }

    static std::span<const Vec3> checkPoints() {
        static const std::array<Vec3, 5> points{Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0),
                                                Vec3(0, 0, 0.5)};
        return points;
    }
};

} // namespace flexgraph::fem::element
