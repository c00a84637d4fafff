#pragma once
/// The rest geometry of a linear triangle in 3-D, and the map from its corner
/// positions to its 3 x 2 deformation gradient.
///
/// The rest frame is the triangle's own plane, with orthonormal axes
/// T = [t1 t2] (3 x 2): t1 along the edge X1 - X0 and t2 in the plane towards
/// X2 (SOFA's frame of the rest triangle). In it the rest edges are
/// Dm = T^T [X1-X0 X2-X0] (2 x 2, upper triangular, det Dm = 2 A > 0), and the
/// current edges Ds = [x1-x0 x2-x0] (3 x 3 x 2) give F = Ds Dm^-1 (3 x 2): F maps
/// the rest plane's 2-D coordinates to the current 3-D positions, F = T at rest.
/// vec(F) stacks F's two columns (F(i, J) is entry i + 3 J).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/math/Types.h"

namespace flexgraph::shell {

using Mat2 = Eigen::Matrix2d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

struct RestTriangle {
    std::array<Index, 3> nodes{};
    Mat32 frame = Mat32::Zero(); ///< T: the rest plane's axes (world coordinates)
    Mat2 restInverse;            ///< Dm^-1 (1/m)
    double area = 0;             ///< A (m^2)

    /// g_a, the gradient of corner a's shape function in the rest plane's
    /// coordinates (1/m): rows of Dm^-1 for corners 1 and 2, minus their sum for 0.
    Eigen::Vector2d shapeGradient(int a) const {
        if (a == 0)
            return -(restInverse.row(0) + restInverse.row(1)).transpose();
        return restInverse.row(a - 1).transpose();
    }
};

/// Triangle `index` (nodes a b c) at the rest points. Throws ComponentError when
/// a node is not a point of `rest` (`stateName` says whose) or when the triangle
/// is degenerate: its corners collinear to round-off, |e1 x e2| <= 1e-12 |e1| |e2|.
inline RestTriangle makeRestTriangle(const Triangle& t, std::size_t index, const std::vector<Vec3>& rest,
                                     const std::string& stateName) {
    const std::string name = "triangle " + std::to_string(index) + " (nodes " + std::to_string(t[0]) + " " +
                             std::to_string(t[1]) + " " + std::to_string(t[2]) + ")";
    for (Index v : t)
        if (v >= rest.size())
            throw ComponentError(name + " uses point " + std::to_string(v) + ", but " + stateName + " has " +
                                 std::to_string(rest.size()));
    const Vec3 e1 = rest[t[1]] - rest[t[0]], e2 = rest[t[2]] - rest[t[0]];
    const Vec3 normal = e1.cross(e2);
    if (!(normal.norm() > 1e-12 * e1.norm() * e2.norm()) || !normal.allFinite())
        throw ComponentError(name + " is degenerate in the rest shape (area " + text::formatDouble(normal.norm() / 2) +
                             " m^2, its corners are collinear or coincide)");
    RestTriangle r;
    r.nodes = t;
    r.frame.col(0) = e1.normalized();
    r.frame.col(1) = normal.cross(e1).normalized();
    Mat2 dm;
    dm << e1.norm(), r.frame.col(0).dot(e2), 0, r.frame.col(1).dot(e2);
    r.restInverse = dm.inverse();
    r.area = normal.norm() / 2;
    return r;
}

/// F = Ds Dm^-1 from the corners' current positions.
inline Mat32 deformationGradient(const RestTriangle& el, const Vec3& x0, const Vec3& x1, const Vec3& x2) {
    Mat32 ds;
    ds.col(0) = x1 - x0;
    ds.col(1) = x2 - x0;
    return ds * el.restInverse;
}

/// The element's 9 x 9 stiffness V B^T A B (node blocks 3 x 3) for a tangent
/// A = dP/dF (6 x 6) and the element's reference volume V (area times
/// thickness): block (a, c) = V sum_JL g_a[J] A(i + 3J, k + 3L) g_c[L].
inline Mat9 elementStiffness(const RestTriangle& el, const Mat6& tangent, double volume) {
    Eigen::Matrix<double, 3, 2> g; // row a: g_a
    for (int a = 0; a < 3; ++a)
        g.row(a) = el.shapeGradient(a).transpose();
    Mat9 k;
    for (int a = 0; a < 3; ++a)
        for (int c = a; c < 3; ++c) {
            Mat3 block = Mat3::Zero();
            for (int J = 0; J < 2; ++J)
                for (int L = 0; L < 2; ++L)
                    block += (g(a, J) * g(c, L)) * tangent.block<3, 3>(3 * J, 3 * L);
            k.block<3, 3>(3 * a, 3 * c) = volume * block;
            if (c != a)
                k.block<3, 3>(3 * c, 3 * a) = volume * block.transpose();
        }
    return k;
}

} // namespace flexgraph::shell
