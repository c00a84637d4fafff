#include "components/fem/material/CorotatedElastic.h"

#include <cmath>
#include <limits>

#include "components/fem/material/PolarRotation.h"

namespace flexgraph::fem {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// The 3 x 9 map T with T vec(dF) = axial(R^T dF - dF^T R); its transpose
/// maps w to vec(R [w]x). Row k holds R's column k+2 at F's column k+1 and
/// minus R's column k+1 at F's column k+2 (indices mod 3).
Eigen::Matrix<double, 3, 9> twistMap(const Mat3& R) {
    Eigen::Matrix<double, 3, 9> T = Eigen::Matrix<double, 3, 9>::Zero();
    for (int k = 0; k < 3; ++k) {
        const int next = (k + 1) % 3, last = (k + 2) % 3;
        for (int m = 0; m < 3; ++m) {
            T(k, vecIndex(m, next)) = R(m, last);
            T(k, vecIndex(m, last)) = -R(m, next);
        }
    }
    return T;
}
} // namespace

bool CorotatedElastic::evaluateByPolarIteration(const Mat3& F, bool withTangent, Evaluation& e) const {
    Mat3 R;
    if (!polarRotation(F, R))
        return false;
    const Mat3 S = R.transpose() * F; // symmetric to round-off
    const double strainTrace = S.trace() - 3;
    e.energy = mu * (F - R).squaredNorm() + 0.5 * lambda * strainTrace * strainTrace;
    e.stress = 2 * mu * (F - R) + lambda * strainTrace * R;
    if (withTangent) {
        // dP = 2 mu dF + (lambda tr(S - I) - 2 mu) dR + lambda tr(R^T dF) R,
        // with dR = R [w]x: the skew part of R^T dF = [w]x S + dS gives
        // (tr S I - S) w = axial(R^T dF - dF^T R) = T vec(dF), so
        // vec(dR) = T^T (tr S I - S)^-1 T vec(dF): symmetric, rank 3.
        const Mat3 symmetric = 0.5 * (S + S.transpose());
        const Mat3 twistInverse = (symmetric.trace() * Mat3::Identity() - symmetric).inverse();
        const Eigen::Matrix<double, 3, 9> T = twistMap(R);
        const Eigen::Matrix<double, 3, 9> GT = twistInverse * T;
        e.tangent.noalias() = (lambda * strainTrace - 2 * mu) * T.transpose().lazyProduct(GT);
        e.tangent.noalias() += lambda * vec(R) * vec(R).transpose();
        e.tangent.diagonal().array() += 2 * mu;
    }
    return true;
}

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

CorotatedElastic::Evaluation CorotatedElastic::outOfRangeEvaluation(bool withTangent) {
    Evaluation e;
    e.energy = std::numeric_limits<double>::infinity();
    e.stress = Mat3::Constant(nan);
    if (withTangent)
        e.tangent = Mat9::Constant(nan);
    return e;
}

CorotatedElastic::Evaluation CorotatedElastic::evaluate(const Mat3& F, bool withTangent) const {
    if (outOfRange(F))
        return outOfRangeEvaluation(withTangent);
    Evaluation e;
    if (!evaluateByPolarIteration(F, withTangent, e))
        e = evaluateBySvd(F, withTangent);
    return e;
}

CorotatedElastic::Evaluation CorotatedElastic::evaluateBySvd(const Mat3& F, bool withTangent) const {
    if (outOfRange(F))
        return outOfRangeEvaluation(withTangent);
    Evaluation e;
    const SignedSvd svd = signedSvd(F);
    e.energy = energyOf(svd.sigma);
    e.stress = svd.U * principalStress(svd.sigma).asDiagonal() * svd.V.transpose();
    if (withTangent)
        e.tangent = tangentOf(svd);
    return e;
}

double CorotatedElastic::energy(const Mat3& F) const {
    return evaluate(F, false).energy;
}

Mat3 CorotatedElastic::stress(const Mat3& F) const {
    return evaluate(F, false).stress;
}

Mat9 CorotatedElastic::tangent(const Mat3& F) const {
    return evaluate(F, true).tangent;
}

Mat3 CorotatedElastic::corotatedStrain(const Mat3& F) {
    const SignedSvd svd = signedSvd(F);
    return svd.V * (svd.sigma - Vec3::Ones()).asDiagonal() * svd.V.transpose();
}

} // namespace flexgraph::fem
