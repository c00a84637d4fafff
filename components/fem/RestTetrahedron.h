#pragma once
/// The rest geometry of a linear tetrahedron, checked: what the FEM force
/// field and MeshMatrixMass both need from a tetrahedral topology; and the
/// linear map from its corner positions to F.

#include <string>
#include <vector>

#include "components/fem/material/HyperelasticTensor.h"
#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/math/Types.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph::fem {

/// Dm = [X1-X0 X2-X0 X3-X0] of tetrahedron `index` at the rest points. Throws
/// ComponentError when it uses a point `rest` lacks (`stateName` says whose)
/// or when its volume det(Dm) / 6 is not positive.
inline Mat3 restEdges(const Tetrahedron& t, std::size_t index, const std::vector<Vec3>& rest,
                      const std::string& stateName) {
    for (Index v : t)
        if (!indexBelow(v, rest.size()))
            throw ComponentError("tetrahedron " + std::to_string(index) + " uses point " + std::to_string(v) +
                                 ", but " + stateName + " has " + std::to_string(rest.size()));
    Mat3 dm;
    for (int a = 0; a < 3; ++a)
        dm.col(a) = rest[t[a + 1]] - rest[t[0]];
    const double volume = dm.determinant() / 6;
    if (!(volume > 0))
        throw ComponentError("tetrahedron " + std::to_string(index) + " is inverted or flat in the rest shape " +
                             "(volume " + text::formatDouble(volume) + " m^3): reorder its vertices");
    return dm;
}

using Mat9x12 = Eigen::Matrix<double, 9, 12>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// B = dvec(F)/dx (9 x 12, x the corners' positions stacked) for
/// F = Ds Dm^-1: F_iJ = sum_a (x_a+1 - x_0)_i Dm^-1_aJ (column-major vec(F)).
inline Mat9x12 gradientMap(const Mat3& restInverse) {
    Mat9x12 b = Mat9x12::Zero();
    for (int J = 0; J < 3; ++J)
        for (int i = 0; i < 3; ++i) {
            double sum = 0;
            for (int a = 0; a < 3; ++a) {
                b(i + 3 * J, 3 * (a + 1) + i) = restInverse(a, J);
                sum += restInverse(a, J);
            }
            b(i + 3 * J, i) = -sum;
        }
    return b;
}

/// The element stiffness V B^T A B (12 x 12, node blocks 3 x 3) without
/// forming B: with the shape gradients g_0..g_3 (rows of Dm^-T, g_0 = -g_1 -
/// g_2 - g_3), block (a, c) is V sum_JL g_a[J] A(i + 3J, k + 3L) g_c[L]. A is
/// symmetric, so block (c, a) is block (a, c) transposed: about a quarter of
/// the products of the dense form.
inline Mat12 elementStiffness(const Mat3& restInverse, const Mat9& tangent, double volume) {
    Eigen::Matrix<double, 4, 3> g;
    g.bottomRows<3>() = restInverse;
    g.row(0) = -restInverse.colwise().sum();
    // AG(i + 3J, 3c + k) = sum_L A(i + 3J, k + 3L) g_c[L]
    Eigen::Matrix<double, 9, 12> ag;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k)
            ag.col(3 * c + k) = tangent.col(k) * g(c, 0) + tangent.col(k + 3) * g(c, 1) + tangent.col(k + 6) * g(c, 2);
    Mat12 out;
    for (int a = 0; a < 4; ++a)
        for (int c = a; c < 4; ++c) {
            const Mat3 block = volume * (g(a, 0) * ag.block<3, 3>(0, 3 * c) + g(a, 1) * ag.block<3, 3>(3, 3 * c) +
                                         g(a, 2) * ag.block<3, 3>(6, 3 * c));
            out.block<3, 3>(3 * a, 3 * c) = block;
            if (c != a)
                out.block<3, 3>(3 * c, 3 * a) = block.transpose();
        }
    return out;
}

} // namespace flexgraph::fem
