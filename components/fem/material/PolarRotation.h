#pragma once
/// The rotation of the polar decomposition F = R S (R a rotation, S
/// symmetric positive definite) of a 3 x 3 matrix with det F > 0, by the
/// scaled Newton iteration (Higham 1986, "Computing the polar decomposition,
/// with applications"):
///   X_0 = F,  X_{k+1} = (g_k X_k + X_k^-T / g_k) / 2,  g_k = |det X_k|^(-1/3),
/// which converges quadratically to R. It is what the corotated element
/// needs of the SVD (R, and S = R^T F for the tangent) at a fraction of the
/// cost of Eigen's 3 x 3 JacobiSVD: about four iterations of a cofactor
/// inverse near the rest shape.
///
/// The iteration is used only where it is well conditioned: det F above a
/// small fraction of |F|^3 (not inverted, not nearly flat). Elsewhere, and
/// should it not converge, polarRotation returns false and the caller takes
/// the signed SVD (SignedSvd.h), which also handles inverted elements.

#include <cmath>

#include "framework/math/Types.h"

namespace flexgraph::fem {

/// det F / |F|_F^3 below this (|F|_F^3 >= 3^1.5 det F for any F) sends an
/// element to the SVD: its two smallest singular values are then far below the
/// largest, and Newton's iteration slows down.
inline constexpr double polarIterationMinimumConditioning = 1e-4;

/// Writes F's polar rotation to R and returns true; false (R unspecified)
/// when F is not well conditioned enough for the iteration (see above).
inline bool polarRotation(const Mat3& F, Mat3& R) {
    const double size = F.norm();
    const double det = F.determinant();
    if (!(det > polarIterationMinimumConditioning * size * size * size))
        return false;
    // Each iteration squares the relative error; once the step is below
    // 1e-9, the iterate is within about 1e-18 of R, under round-off.
    constexpr double converged = 1e-9;
    constexpr int maxIterations = 30;
    Mat3 X = F;
    double detX = det;
    double step = 1;
    for (int k = 0; k < maxIterations; ++k) {
        // X^-T = cofactor(X) / det X; the cofactor of a 3 x 3 matrix is the
        // matrix of cross products of its columns.
        Mat3 cofactor;
        cofactor.col(0) = X.col(1).cross(X.col(2));
        cofactor.col(1) = X.col(2).cross(X.col(0));
        cofactor.col(2) = X.col(0).cross(X.col(1));
        // The scaling speeds up the first iterations of a strongly stretched
        // F; near convergence (g ~ 1) it is dropped, as it only adds round-off.
        const double g = step > 1e-2 ? std::cbrt(1 / detX) : 1.0;
        const Mat3 next = 0.5 * (g * X + cofactor / (g * detX));
        step = (next - X).norm();
        X = next;
        if (step < converged * std::sqrt(3.0)) {
            R = X;
            return true;
        }
        detX = X.determinant();
        if (!(detX > 0))
            return false;
    }
    return false;
}

} // namespace flexgraph::fem
