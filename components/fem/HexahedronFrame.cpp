// The frame functions are written once as templates on the scalar type and
// evaluated on double (the value), on first-order AutoDiff scalars (the
// gradient) and on nested ones (the Hessian). The polar rotation has no
// closed form: Q-bar is computed by SVD in double, and its variation
// Q = Q-bar exp([theta]x) solves the symmetry condition
//   r(theta) = vee(A - A^T) = 0,  A = exp(-[theta]x) Q-bar^T M,
// whose Jacobian at theta = 0 is -(tr S I - S), S = Q-bar^T M-bar (from
// [theta]x S + S [theta]x = [(tr S I - S) theta]x for symmetric S). The
// fixed-point iteration theta <- theta + (tr S I - S)^-1 r(theta), run on
// truncated Taylor series, gains one order per pass: two passes give theta's
// first and second derivatives exactly, and exp([theta]x) = I + T + T^2 / 2
// holds to the same order (theta's value is 0).

#include "components/fem/HexahedronFrame.h"

#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include <Eigen/Core>
#include <Eigen/SVD>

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

template <class T>
Mat3T<T> skew(const Vec3T<T>& t) {
    Mat3T<T> s;
    s << T(0.0), -t.z(), t.y(), t.z(), T(0.0), -t.x(), -t.y(), t.x(), T(0.0);
    return s;
}

/// Q-bar exp([theta]x) with theta from the fixed-point iteration above.
template <class T>
Mat3T<T> polarFrame(const Mat3T<T>& m, const Mat3& rotation, const Mat3& stretch) {
    const Mat3 inverse = (stretch.trace() * Mat3::Identity() - stretch).inverse();
    const Mat3T<T> n = rotation.transpose().template cast<T>() * m;
    const Mat3T<T> identity = Mat3::Identity().template cast<T>();
    Vec3T<T> theta = Vec3::Zero().template cast<T>();
    for (int pass = 0; pass < 2; ++pass) {
        const Mat3T<T> t = skew<T>(theta);
        const Mat3T<T> a = (identity - t + T(0.5) * (t * t)) * n;
        const Vec3T<T> r(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
        theta += inverse.template cast<T>() * r;
    }
    const Mat3T<T> t = skew<T>(theta);
    return rotation.template cast<T>() * (identity + t + T(0.5) * (t * t));
}

/// The polar decomposition M = Q S of a matrix with det M > 0.
void polarDecomposition(const Mat3& m, Mat3& rotation, Mat3& stretch) {
    const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    rotation = svd.matrixU() * svd.matrixV().transpose();
    stretch = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
}

template <class T>
Mat3T<T> frameOf(FrameMethod method, const Mat3T<T>& m, const Mat3& value) {
    if (method == FrameMethod::Large)
        return largeFrame<T>(m);
    Mat3 rotation, stretch;
    polarDecomposition(value, rotation, stretch);
    return polarFrame<T>(m, rotation, stretch);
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
    Mat3T<First> m;
    for (int k = 0; k < 9; ++k)
        m(k % 3, k / 3) = First(edges(k % 3, k / 3), 9, k);
    const Mat3T<First> q = frameOf<First>(method, m, edges);
    for (int k = 0; k < 9; ++k) {
        out.q(k % 3, k / 3) = q(k % 3, k / 3).value();
        for (int d = 0; d < 9; ++d)
            out.d[d](k % 3, k / 3) = q(k % 3, k / 3).derivatives()(d);
    }
}

void frame(FrameMethod method, const Mat3& edges, FrameSecondDerivatives& out) {
    Mat3T<Second> m;
    for (int k = 0; k < 9; ++k) {
        Second& s = m(k % 3, k / 3);
        s.value() = First(edges(k % 3, k / 3), 9, k);
        for (int d = 0; d < 9; ++d)
            s.derivatives()(d) = First(d == k ? 1.0 : 0.0, Gradient::Zero());
    }
    const Mat3T<Second> q = frameOf<Second>(method, m, edges);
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

} // namespace flexgraph::fem::hex
