#pragma once
/// The rotation of the polar decomposition F = R S (R a rotation, S
/// symmetric positive definite) of a 3 x 3 matrix with det F > 0, by the
/// scaled Newton iteration (Higham 1986, "Computing the polar decomposition,
/// with applications"):
///   X_0 = F,  X_{k+1} = (g_k X_k + X_k^-T / g_k) / 2,  g_k = (det X_k)^(-1/3)
/// (g_k = 1 once det X_k is within 1e-2 of 1), which converges quadratically
/// to R. It is what the corotated element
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
    // Each iteration squares the relative error; once the step is below
    // 1e-9, the iterate is within about 1e-18 of R, under round-off.
    constexpr double converged = 1e-9;
    constexpr int maxIterations = 30;
    Mat3 X = F;
    for (int k = 0; k < maxIterations; ++k) {
        // X^-T = cofactor(X) / det X; the cofactor of a 3 x 3 matrix is the
        // matrix of cross products of its columns.
        Mat3 cofactor;
        cofactor.col(0) = X.col(1).cross(X.col(2));
        cofactor.col(1) = X.col(2).cross(X.col(0));
        cofactor.col(2) = X.col(0).cross(X.col(1));
        const double det = X.col(0).dot(cofactor.col(0));
        if (k == 0 ? !(det > polarIterationMinimumConditioning * size * size * size) : !(det > 0))
            return false;
        // The scaling speeds up the first iterations of a strongly stretched
        // or compressed X; near det X = 1 (most elements, from the start) it
        // is left out, as it only costs a cube root.
        const double g = std::abs(det - 1) > 1e-2 ? std::cbrt(1 / det) : 1.0;
        const Mat3 next = 0.5 * (g * X + cofactor / (g * det));
        const double step = (next - X).squaredNorm();
        X = next;
        if (step < 3 * converged * converged) {
            R = X;
            return true;
        }
    }
    return false;
}

} // namespace flexgraph::fem
