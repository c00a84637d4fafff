#pragma once
/// The rotation-variant singular value decomposition of a 3 x 3 matrix
/// (Irving, Teran and Fedkiw 2004, "Invertible finite elements"):
/// F = U diag(sigma) V^T with U and V proper rotations (det = +1) and
/// sigma_1 >= sigma_2 >= |sigma_3|; sigma_3 carries the sign of det F, so an
/// inverted element has one negative singular value instead of a reflection
/// in U or V. U V^T is then the rotation closest to F among rotations, also
/// when F is inverted, and equals F's polar rotation when det F > 0.

#include <Eigen/SVD>

#include "framework/math/Types.h"

namespace flexgraph::fem {

struct SignedSvd {
    Mat3 U; ///< rotation
    Mat3 V; ///< rotation
    Vec3 sigma;
};

inline SignedSvd signedSvd(const Mat3& F) {
    const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    SignedSvd s{svd.matrixU(), svd.matrixV(), svd.singularValues()};
    // Eigen's U and V are orthogonal; flipping the last column of a reflection
    // (and the sign of the smallest singular value with it) keeps F = U S V^T.
    if (s.U.determinant() < 0) {
        s.U.col(2) = -s.U.col(2);
        s.sigma[2] = -s.sigma[2];
    }
    if (s.V.determinant() < 0) {
        s.V.col(2) = -s.V.col(2);
        s.sigma[2] = -s.sigma[2];
    }
    return s;
}

} // namespace flexgraph::fem
