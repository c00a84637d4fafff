#pragma once
/// The 4-node linear tetrahedron on the reference tetrahedron
/// {r, s, t >= 0, r + s + t <= 1}: node 0 at the origin, nodes 1, 2, 3 at the
/// unit points of r, s, t; N = (1 - r - s - t, r, s, t).
///
/// Quadrature: the 5-point rule exact for cubic polynomials (Zienkiewicz,
/// Taylor & Zhu, The Finite Element Method: Its Basis and Fundamentals,
/// 7th ed., Table 6.4): the centroid with weight -4/5, and the four points
/// of barycentric coordinates (1/2, 1/6, 1/6, 1/6) with 9/20 each, times the
/// reference volume 1/6. Cubic is what rho N_a N_b needs with a density
/// interpolated linearly from the nodes (FEMMass); the strain of the linear
/// tetrahedron is constant, so its stiffness is exact with any rule.

#include <array>
#include <span>

#include <Eigen/Core>

#include "components/fem/element/QuadraturePoint.h"

namespace flexgraph::fem::element {

struct LinearTetrahedronShape {
    static constexpr int nodes = 4;
    static constexpr const char* name = "Tetrahedron";
    static constexpr const char* plural = "tetrahedra";
    using Values = Eigen::Matrix<double, nodes, 1>;
    using Gradients = Eigen::Matrix<double, nodes, 3>; ///< dN_a/dxi_k: row a, column k

    static Values values(const Vec3& xi) { return Values(1 - xi.sum(), xi.x(), xi.y(), xi.z()); }

    static Gradients gradients(const Vec3&) {
        Gradients g;
        g << -1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1;
        return g;
    }

    static std::span<const QuadraturePoint> quadrature() {
        static const std::array<QuadraturePoint, 5> rule{{
            {Vec3(0.25, 0.25, 0.25), -4.0 / 5 / 6},
            {Vec3(1.0 / 6, 1.0 / 6, 1.0 / 6), 9.0 / 20 / 6},
            {Vec3(0.5, 1.0 / 6, 1.0 / 6), 9.0 / 20 / 6},
            {Vec3(1.0 / 6, 0.5, 1.0 / 6), 9.0 / 20 / 6},
            {Vec3(1.0 / 6, 1.0 / 6, 0.5), 9.0 / 20 / 6},
        }};
        return rule;
    }

    /// Natural points where the Jacobian's sign is checked (constant here).
    static std::span<const Vec3> checkPoints() {
        static const std::array<Vec3, 1> points{Vec3(0.25, 0.25, 0.25)};
        return points;
    }
};

} // namespace flexgraph::fem::element
