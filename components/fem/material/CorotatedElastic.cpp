#include "components/fem/material/CorotatedElastic.h"

#include <cmath>
#include <limits>

namespace flexgraph::fem {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
} // namespace

double CorotatedElastic::energyOf(const Vec3& s) const {
    const double trace = s.sum() - 3;
    return mu * (s - Vec3::Ones()).squaredNorm() + 0.5 * lambda * trace * trace;
}

Vec3 CorotatedElastic::principalStress(const Vec3& s) const {
    return 2 * mu * (s - Vec3::Ones()) + Vec3::Constant(lambda * (s.sum() - 3));
}

Mat9 CorotatedElastic::tangentOf(const SignedSvd& svd) const {
    const Vec3& s = svd.sigma;
    const Vec3 w = principalStress(s);
    // vec(U M V^T) = (V kron U) vec(M): column (i, j) of k is vec(u_i v_j^T).
    Mat9 k;
    for (int J = 0; J < 3; ++J)
        for (int L = 0; L < 3; ++L)
            k.block<3, 3>(3 * J, 3 * L) = svd.V(J, L) * svd.U;
    // In the SVD basis, dP~ = A~ dM~ (dM~ = U^T dF V, dP~ = U^T dP V), and A~
    // is sparse: lambda + 2 mu [i = j] between the diagonal entries (ii, jj),
    // and a block [a b; b a] on each off-diagonal pair (ij, ji). So
    // A = k A~ k^T is formed as k W with W = A~ k^T built row by row, and
    // k W as a coefficient-based product (a general 9 x 9 product would go
    // through Eigen's blocked GEMM, slower at this size).
    Mat9 W;
    const Eigen::Matrix<double, 1, 9> traceRow =
        (k.col(vecIndex(0, 0)) + k.col(vecIndex(1, 1)) + k.col(vecIndex(2, 2))).transpose();
    for (int i = 0; i < 3; ++i)
        W.row(vecIndex(i, i)) = lambda * traceRow + 2 * mu * k.col(vecIndex(i, i)).transpose();
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            double sum = s[i] + s[j];
            if (std::abs(sum) < minimumTwistDenominator)
                sum = std::copysign(minimumTwistDenominator, sum);
            const double flip = 2 * mu, twist = (w[i] + w[j]) / sum;
            const double a = 0.5 * (flip + twist), b = 0.5 * (flip - twist);
            const int ij = vecIndex(i, j), ji = vecIndex(j, i);
            W.row(ij) = a * k.col(ij).transpose() + b * k.col(ji).transpose();
            W.row(ji) = b * k.col(ij).transpose() + a * k.col(ji).transpose();
        }
    return k.lazyProduct(W);
}

CorotatedElastic::Evaluation CorotatedElastic::evaluate(const Mat3& F, bool withTangent) const {
    Evaluation e;
    if (outOfRange(F)) {
        e.energy = std::numeric_limits<double>::infinity();
        e.stress = Mat3::Constant(nan);
        if (withTangent)
            e.tangent = Mat9::Constant(nan);
        return e;
    }
    const SignedSvd svd = signedSvd(F);
    e.energy = energyOf(svd.sigma);
    e.stress = svd.U * principalStress(svd.sigma).asDiagonal() * svd.V.transpose();
    if (withTangent)
        e.tangent = tangentOf(svd);
    return e;
}

double CorotatedElastic::energy(const Mat3& F) const {
    if (outOfRange(F))
        return std::numeric_limits<double>::infinity();
    return energyOf(signedSvd(F).sigma);
}

Mat3 CorotatedElastic::stress(const Mat3& F) const {
    return evaluate(F, false).stress;
}

Mat9 CorotatedElastic::tangent(const Mat3& F) const {
    if (outOfRange(F))
        return Mat9::Constant(nan);
    return tangentOf(signedSvd(F));
}

Mat3 CorotatedElastic::corotatedStrain(const Mat3& F) {
    const SignedSvd svd = signedSvd(F);
    return svd.V * (svd.sigma - Vec3::Ones()).asDiagonal() * svd.V.transpose();
}

} // namespace flexgraph::fem
