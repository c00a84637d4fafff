#pragma once
/// The 6-node linear prism (wedge, SOFA's Prism and CalculiX's C3D6 order):
/// nodes 0 1 2 the bottom triangle, 3 4 5 the top one above them. On the
/// reference prism {r, s >= 0, r + s <= 1} x [-1, 1] (natural r, s, t):
///   N = (L0, r, s) (1 - t)/2 for 0 1 2, and (L0, r, s) (1 + t)/2 for 3 4 5,
/// L0 = 1 - r - s.
///
/// Quadrature: the product of the 4-point triangle rule exact for cubics
/// (Zienkiewicz, Taylor & Zhu, The Finite Element Method: Its Basis and
/// Fundamentals, 7th ed., Table 6.3: the centroid with weight -27/48, the
/// points (3/5, 1/5, 1/5) permuted with 25/48, times the area 1/2) and the
/// 2-point Gauss rule in t: 8 points, exact for polynomials of degree 3 in
/// (r, s) and in t. That integrates rho N_a N_b with a linearly interpolated
/// density, and the stiffness of a prism whose map is affine, exactly.

#include <array>
#include <span>

#include <Eigen/Core>

#include "components/fem/element/QuadraturePoint.h"

namespace flexgraph::fem::element {

struct LinearPrismShape {
    static constexpr int nodes = 6;
    static constexpr const char* name = "Prism";
    static constexpr const char* plural = "prisms";
    using Values = Eigen::Matrix<double, nodes, 1>;
    using Gradients = Eigen::Matrix<double, nodes, 3>;

    static Values values(const Vec3& xi) {
        const Vec3 triangle(1 - xi.x() - xi.y(), xi.x(), xi.y());
        Values n;
        n << triangle * (1 - xi.z()) / 2, triangle * (1 + xi.z()) / 2;
        return n;
    }

    static Gradients gradients(const Vec3& xi) {
        const Vec3 triangle(1 - xi.x() - xi.y(), xi.x(), xi.y());
        const Eigen::Matrix<double, 3, 2> dTriangle{{-1, -1}, {1, 0}, {0, 1}};
        Gradients g;
        for (int layer = 0; layer < 2; ++layer) {
            const double side = layer == 0 ? -1 : 1, along = (1 + side * xi.z()) / 2;
            g.block<3, 2>(3 * layer, 0) = dTriangle * along;
            g.block<3, 1>(3 * layer, 2) = triangle * side / 2;
        }
        return g;
    }

    static std::span<const QuadraturePoint> quadrature() {
        static const std::array<QuadraturePoint, 8> rule = [] {
            const std::array<Vec3, 4> triangle{Vec3(1.0 / 3, 1.0 / 3, -27.0 / 96), Vec3(0.6, 0.2, 25.0 / 96),
                                               Vec3(0.2, 0.6, 25.0 / 96), Vec3(0.2, 0.2, 25.0 / 96)};
            std::array<QuadraturePoint, 8> r;
            int q = 0;
            for (double t : gaussLegendre2())
                for (const Vec3& p : triangle)
                    r[q++] = {Vec3(p.x(), p.y(), t), p.z()};
            return r;
        }();
        return rule;
    }

    static std::span<const Vec3> checkPoints() {
        static const std::array<Vec3, 7> points{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(0, 1, -1),           Vec3(0, 0, 1),
                                                Vec3(1, 0, 1),  Vec3(0, 1, 1),  Vec3(1.0 / 3, 1.0 / 3, 0)};
        return points;
    }
};

} // namespace flexgraph::fem::element
