#pragma once
/// The 8-node trilinear hexahedron in SOFA's corner order, on [-1, 1]^3
/// (components/fem/HexahedronShape.h: corner signs, N_a = prod (1 + s_ak
/// xi_k) / 8), with the 2 x 2 x 2 Gauss rule (full integration, as SOFA
/// and CalculiX's C3D8): exact for polynomials of degree 3 in each natural
/// coordinate, so for rho N_a N_b with a linearly interpolated density, and
/// for the stiffness of a parallelepiped.

#include <array>
#include <span>

#include <Eigen/Core>

#include "components/fem/HexahedronShape.h"
#include "components/fem/element/QuadraturePoint.h"

namespace flexgraph::fem::element {

struct TrilinearHexahedronShape {
    static constexpr int nodes = 8;
    static constexpr const char* name = "Hexahedron";
    static constexpr const char* plural = "hexahedra";
    using Values = Eigen::Matrix<double, nodes, 1>;
    using Gradients = Eigen::Matrix<double, nodes, 3>;

    static Values values(const Vec3& xi) {
        Values n;
        for (int a = 0; a < 8; ++a)
            n[a] = (Vec3::Ones() + hex::cornerSign(a).cwiseProduct(xi)).prod() / 8;
        return n;
    }

    static Gradients gradients(const Vec3& xi) { return hex::naturalGradients(xi); }

    static std::span<const QuadraturePoint> quadrature() {
        static const std::array<QuadraturePoint, 8> rule = [] {
            std::array<QuadraturePoint, 8> r;
            for (int a = 0; a < 8; ++a)
                r[a] = {hex::gaussPoints()[a], 1.0};
            return r;
        }();
        return rule;
    }

    static std::span<const Vec3> checkPoints() {
        static const std::array<Vec3, 9> points = [] {
            std::array<Vec3, 9> p;
            for (int a = 0; a < 8; ++a)
                p[a] = hex::cornerSign(a);
            p[8] = Vec3::Zero();
            return p;
        }();
        return points;
    }
};

} // namespace flexgraph::fem::element
