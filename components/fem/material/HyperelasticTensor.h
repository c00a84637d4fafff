#pragma once
/// The 9-vector and 9 x 9 matrix conventions shared by the hyperelastic
/// materials, and the few fourth-order tensors their tangents are made of.
///
/// Convention: vec(F) stacks the columns of F (Eigen's column-major storage),
/// so F(i, J) is entry i + 3 J of vec(F). A tangent A = dP/dF is the 9 x 9
/// matrix with A(i + 3 J, k + 3 L) = dP_iJ / dF_kL = d2W / dF_iJ dF_kL; it is
/// symmetric (major symmetry) because P is the gradient of W. With this
/// convention vec(A dX B) = (B^T kron A) vec(dX).

#include <Eigen/Core>

#include "framework/math/Types.h"

namespace flexgraph::fem {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

/// Index of F(i, J) in vec(F).
constexpr int vecIndex(int i, int J) {
    return i + 3 * J;
}

/// vec(A) as a view, without a copy.
inline Eigen::Map<const Vec9> vec(const Mat3& A) {
    return Eigen::Map<const Vec9>(A.data());
}

/// M with M vec(dF) = vec(dF S): M(iJ, kL) = delta_ik S_LJ.
inline Mat9 rightProduct(const Mat3& S) {
    Mat9 M = Mat9::Zero();
    for (int J = 0; J < 3; ++J)
        for (int L = 0; L < 3; ++L)
            for (int i = 0; i < 3; ++i)
                M(vecIndex(i, J), vecIndex(i, L)) = S(L, J);
    return M;
}

/// M with M vec(dF) = vec(B dF): M(iJ, kL) = B_ik delta_JL.
inline Mat9 leftProduct(const Mat3& B) {
    Mat9 M = Mat9::Zero();
    for (int J = 0; J < 3; ++J)
        M.block<3, 3>(3 * J, 3 * J) = B;
    return M;
}

/// M with M vec(dF) = vec(A dF^T B): M(iJ, kL) = A_iL B_kJ. With A = B =
/// F^-T it is minus the derivative of F^-T, since d(F^-1) = -F^-1 dF F^-1.
inline Mat9 transposedSandwich(const Mat3& A, const Mat3& B) {
    Mat9 M;
    for (int J = 0; J < 3; ++J)
        for (int i = 0; i < 3; ++i)
            for (int L = 0; L < 3; ++L)
                for (int k = 0; k < 3; ++k)
                    M(vecIndex(i, J), vecIndex(k, L)) = A(i, L) * B(k, J);
    return M;
}

} // namespace flexgraph::fem
