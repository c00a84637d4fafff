#pragma once
/// The rest-shape integrals of an isoparametric element (any Shape of this
/// folder): x(xi) = sum_a X_a N_a(xi), J = dX/dxi. At each quadrature point
/// q it keeps the shape functions N_a, their gradients dN_a/dX = dN_a/dxi
/// J^-1 (1/m) and the volume weight w_q |det J| (m^3), from which
///   volume         V    = sum_q w_q |det J|
///   stiffness      K    = sum_q B_q^T C B_q w_q |det J|            (N/m)
///   mass           M_ab = sum_q rho(xi_q) N_a N_b w_q |det J|      (kg)
/// with B the engineering strain map in SOFA's order (xx, yy, zz, xy, yz,
/// zx), C the isotropic Hooke matrix, rho(xi) = sum_c rho_c N_c the
/// density interpolated from the nodes.
///
/// Either orientation of the nodes is accepted (SOFA's scenes list
/// pyramids of both), so det J must keep one sign, and stay clear of zero,
/// over the element: an element whose det J changes sign or vanishes at a
/// check point or a quadrature point is inverted or degenerate, an error.

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

#include "components/fem/HexahedronShape.h"
#include "framework/core/Text.h"

namespace flexgraph::fem::element {

template <class Shape>
class IsoparametricElement {
public:
    static constexpr int N = Shape::nodes;
    static constexpr int D = 3 * N;
    using Nodes = Eigen::Matrix<double, 3, N>;
    using Stiffness = Eigen::Matrix<double, D, D>;
    using Mass = Eigen::Matrix<double, N, N>;
    using StrainMap = Eigen::Matrix<double, 6, D>;
    using Gradients = Eigen::Matrix<double, N, 3>;

    /// Why the rest shape `rest` is not a valid element ("det J = 0 at ..."),
    /// or nothing when it is.
    static std::optional<std::string> invalidity(const Nodes& rest) {
        double smallest = std::numeric_limits<double>::infinity(), largest = -smallest;
        const auto visit = [&](const Vec3& xi) {
            const double d = (rest * Shape::gradients(xi)).determinant();
            smallest = std::min(smallest, d), largest = std::max(largest, d);
        };
        for (const Vec3& xi : Shape::checkPoints())
            visit(xi);
        for (const auto& q : Shape::quadrature())
            visit(q.xi);
        const double scale = std::max(std::abs(smallest), std::abs(largest));
        if (smallest * largest > 1e-12 * scale * scale)
            return std::nullopt;
        return "det(dX/dxi) ranges over [" + text::formatDouble(smallest) + ", " + text::formatDouble(largest) +
               "] on the element: it is degenerate, or its nodes are not in SOFA's " + Shape::name + " order";
    }

    /// The element at rest nodes `rest` (m); must be valid (invalidity()).
    explicit IsoparametricElement(const Nodes& rest) {
        const auto rule = Shape::quadrature();
        if (rule.size() > maxPoints)
            throw std::logic_error(std::string(Shape::name) +
                                   "'s rule has more points than IsoparametricElement holds");
        count_ = rule.size();
        for (std::size_t q = 0; q < rule.size(); ++q) {
            const Gradients natural = Shape::gradients(rule[q].xi);
            const Mat3 j = rest * natural;
            points_[q].values = Shape::values(rule[q].xi);
            points_[q].gradients = natural * j.inverse();
            points_[q].volume = rule[q].weight * std::abs(j.determinant());
            volume_ += points_[q].volume;
        }
    }

    double volume() const { return volume_; }

    /// B at quadrature point q: engineering strain = B u, u the nodal displacements (node-major).
    StrainMap strainMap(std::size_t q) const {
        const Gradients& g = points_[q].gradients;
        StrainMap b = StrainMap::Zero();
        for (int a = 0; a < N; ++a) {
            const int c = 3 * a;
            b(0, c) = g(a, 0), b(1, c + 1) = g(a, 1), b(2, c + 2) = g(a, 2);
            b(3, c) = g(a, 1), b(3, c + 1) = g(a, 0);     // gamma_xy
            b(4, c + 1) = g(a, 2), b(4, c + 2) = g(a, 1); // gamma_yz
            b(5, c) = g(a, 2), b(5, c + 2) = g(a, 0);     // gamma_zx
        }
        return b;
    }

    Stiffness stiffness(double youngModulus, double poissonRatio) const {
        const Mat6 c = hex::isotropicElasticity(youngModulus, poissonRatio);
        Stiffness k = Stiffness::Zero();
        for (std::size_t q = 0; q < pointCount(); ++q) {
            const StrainMap b = strainMap(q);
            k.noalias() += b.transpose() * (points_[q].volume * c) * b;
        }
        return 0.5 * (k + k.transpose()); // exactly symmetric, so that assembled matrices are too
    }

    /// The consistent mass for nodal densities `density` (kg/m^3).
    Mass mass(const Eigen::Matrix<double, N, 1>& density) const {
        Mass m = Mass::Zero();
        for (std::size_t q = 0; q < pointCount(); ++q) {
            const auto& n = points_[q].values;
            m.noalias() += (density.dot(n) * points_[q].volume) * (n * n.transpose());
        }
        return 0.5 * (m + m.transpose());
    }

    std::size_t pointCount() const { return count_; }

private:
    static constexpr std::size_t maxPoints = 12;
    struct Point {
        Eigen::Matrix<double, N, 1> values;
        Gradients gradients; ///< dN_a/dX (1/m)
        double volume = 0;   ///< w_q |det J| (m^3)
    };
    std::array<Point, maxPoints> points_{};
    std::size_t count_ = 0;
    double volume_ = 0;
};

} // namespace flexgraph::fem::element
