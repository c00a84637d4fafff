// The large frame (Gram-Schmidt) is written once as a template on the scalar
// type and evaluated on double (the value), on first-order AutoDiff scalars
// (the gradient) and on nested ones (the Hessian).
//
// The polar rotation has no closed form, but its derivatives do. Q-bar and
// S (M-bar = Q-bar S) come from an SVD; nearby, Q = Q-bar exp([theta]x) with
// theta(M) the root of the symmetry condition
//   r(theta, M) = vee(A - A^T) = 0,   A = exp(-[theta]x) N,   N = Q-bar^T M
// (vee: the axial vector of a skew matrix). At theta = 0:
//   r_theta [v]        = -vee(V N + N^T V)            (V = [v]x), = -D v with
//                        D = tr S I - S at M-bar ([v]x S + S [v]x = [D v]x),
//   r_theta,M_n [v]    = -vee(V N_n + N_n^T V),       N_n = Q-bar^T dM/dM_n,
//   r_theta,theta[v,w] = vee(P - P^T),  P = (V W + W V) / 2 S,
// and r is linear in M. Differentiating r(theta(M), M) = 0 once and twice:
//   theta_m  = D^-1 vee(N_m - N_m^T),
//   theta_mn = D^-1 (r_theta,theta[theta_m, theta_n] + r_theta,M_n[theta_m]
//                    + r_theta,M_m[theta_n]),
// and Q_m = Q-bar [theta_m]x, Q_mn = Q-bar ([theta_mn]x + (T_m T_n + T_n T_m) / 2).
// D is positive definite where det M > 0 (its eigenvalues are sums of two
// singular values).

#include "components/fem/HexahedronFrame.h" // first: it brings Eigen/Core, which AutoDiff needs

#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "components/fem/material/PolarRotation.h"

namespace flexgraph::fem::hex {

namespace {

using Gradient = Eigen::Matrix<double, 9, 1>;
using First = Eigen::AutoDiffScalar<Gradient>;
using Second = Eigen::AutoDiffScalar<Eigen::Matrix<First, 9, 1>>;

template <class T>
using Mat3T = Eigen::Matrix<T, 3, 3>;
template <class T>
using Vec3T = Eigen::Matrix<T, 3, 1>;

template <class T>
Vec3T<T> normalized(const Vec3T<T>& v) {
    using std::sqrt;
    return v / sqrt(v.squaredNorm());
}

template <class T>
Mat3T<T> largeFrame(const Mat3T<T>& m) {
    const Vec3T<T> q0 = normalized<T>(m.col(0));
    const Vec3T<T> q2 = normalized<T>(m.col(0).cross(m.col(1)));
    Mat3T<T> q;
    q << q0, q2.cross(q0), q2;
    return q;
}

Mat3 skew(const Vec3& t) {
    Mat3 s;
    s << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
    return s;
}

/// vee(A - A^T).
Vec3 skewPart(const Mat3& a) {
    return Vec3(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
}

/// The polar decomposition M = Q S of a matrix with det M > 0: by Newton's
/// iteration where it is well conditioned, else by the SVD.
void polarDecomposition(const Mat3& m, Mat3& rotation, Mat3& stretch) {
    if (polarRotation(m, rotation)) {
        const Mat3 s = rotation.transpose() * m;
        stretch = 0.5 * (s + s.transpose());
        return;
    }
    const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    rotation = svd.matrixU() * svd.matrixV().transpose();
    stretch = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
}

/// The polar frame's rotation, N_m and theta_m (header comment).
struct PolarFirstOrder {
    Mat3 rotation, stretch, inverseD;
    std::array<Mat3, 9> n;
    std::array<Vec3, 9> theta;

    explicit PolarFirstOrder(const Mat3& m) {
        polarDecomposition(m, rotation, stretch);
        inverseD = (stretch.trace() * Mat3::Identity() - stretch).inverse();
        for (int k = 0; k < 9; ++k) {
            n[k].setZero();
            n[k].col(k / 3) = rotation.row(k % 3).transpose(); // Q-bar^T e_r e_c^T
            theta[k] = inverseD * skewPart(n[k]);
        }
    }
};

template <class Out>
void largeFrameWithDerivatives(const Mat3& edges, Out& out);

template <>
void largeFrameWithDerivatives(const Mat3& edges, FrameDerivatives& out) {
    Mat3T<First> m;
    for (int k = 0; k < 9; ++k)
        m(k % 3, k / 3) = First(edges(k % 3, k / 3), 9, k);
    const Mat3T<First> q = largeFrame<First>(m);
    for (int k = 0; k < 9; ++k) {
        out.q(k % 3, k / 3) = q(k % 3, k / 3).value();
        for (int d = 0; d < 9; ++d)
            out.d[d](k % 3, k / 3) = q(k % 3, k / 3).derivatives()(d);
    }
}

template <>
void largeFrameWithDerivatives(const Mat3& edges, FrameSecondDerivatives& out) {
    Mat3T<Second> m;
    for (int k = 0; k < 9; ++k) {
        Second& s = m(k % 3, k / 3);
        s.value() = First(edges(k % 3, k / 3), 9, k);
        for (int d = 0; d < 9; ++d)
            s.derivatives()(d) = First(d == k ? 1.0 : 0.0, Gradient::Zero());
    }
    const Mat3T<Second> q = largeFrame<Second>(m);
    for (int k = 0; k < 9; ++k) {
        const Second& s = q(k % 3, k / 3);
        out.q(k % 3, k / 3) = s.value().value();
        for (int d = 0; d < 9; ++d) {
            out.d[d](k % 3, k / 3) = s.value().derivatives()(d);
            for (int e = 0; e < 9; ++e)
                out.dd[d + 9 * e](k % 3, k / 3) = s.derivatives()(d).derivatives()(e);
        }
    }
}

} // namespace

const Eigen::Matrix<double, 8, 3>& edgeWeights() {
    static const Eigen::Matrix<double, 8, 3> w = [] {
        Eigen::Matrix<double, 8, 3> s;
        for (int a = 0; a < 8; ++a)
            s.row(a) = cornerSign(a).transpose() / 4;
        return s;
    }();
    return w;
}

bool frameDefined(FrameMethod method, const Mat3& edges) {
    if (method == FrameMethod::Polar)
        return edges.determinant() > 0;
    const double a = edges.col(0).norm(), b = edges.col(1).norm();
    return a > 0 && edges.col(0).cross(edges.col(1)).norm() > 1e-12 * a * b;
}

Mat3 frame(FrameMethod method, const Mat3& edges) {
    if (method == FrameMethod::Large)
        return largeFrame<double>(edges);
    Mat3 rotation, stretch;
    polarDecomposition(edges, rotation, stretch);
    return rotation;
}

void frame(FrameMethod method, const Mat3& edges, FrameDerivatives& out) {
    if (method == FrameMethod::Large) {
        largeFrameWithDerivatives(edges, out);
        return;
    }
    const PolarFirstOrder p(edges);
    out.q = p.rotation;
    for (int k = 0; k < 9; ++k)
        out.d[k] = p.rotation * skew(p.theta[k]);
}

void frame(FrameMethod method, const Mat3& edges, FrameSecondDerivatives& out) {
    if (method == FrameMethod::Large) {
        largeFrameWithDerivatives(edges, out);
        return;
    }
    const PolarFirstOrder p(edges);
    out.q = p.rotation;
    std::array<Mat3, 9> t;
    for (int k = 0; k < 9; ++k) {
        t[k] = skew(p.theta[k]);
        out.d[k] = p.rotation * t[k];
    }
    for (int m = 0; m < 9; ++m)
        for (int n = m; n < 9; ++n) {
            const Mat3 sym = 0.5 * (t[m] * t[n] + t[n] * t[m]);
            const Vec3 rhs = skewPart(sym * p.stretch) - skewPart(t[m] * p.n[n]) - skewPart(t[n] * p.n[m]);
            out.dd[m + 9 * n] = p.rotation * (skew(p.inverseD * rhs) + sym);
            out.dd[n + 9 * m] = out.dd[m + 9 * n];
        }
}

} // namespace flexgraph::fem::hex
