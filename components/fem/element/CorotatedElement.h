#pragma once
/// One element of SOFA's CorotationalFEMForceField, given an exact energy:
/// any element of N nodes with a linear-elastic stiffness K (N/m, on the rest
/// nodes; IsoparametricElement.h) and one rotation per element.
///
/// SOFA's rotation (PolarDecomposition.h of its Elastic FEM) is the polar
/// rotation Q of the fit matrix H = sum_j (x_j - c)(X_j - c0)^T ("polar",
/// "stable_polar": the rigid fit), or of H (M0 / tr M0)^-1 with
/// M0 = sum_j (X_j - c0)(X_j - c0)^T ("polar_affine", "stable_polar_affine":
/// the affine fit); c, c0 the centroids. Both are H = x W for a constant
/// N x 3 matrix W of the rest shape. Q = I at rest (H is then symmetric
/// positive definite). SOFA's force is f = -Q K u with the corotated
/// displacement
///   u = Q^T (x - c) - (X - c0)                      (3N, node-major).
/// Here the element has the energy E(x) = 1/2 u^T K u (J) and the force is
/// -dE/dx exactly, dQ/dx included (components/fem/HexahedronFrame.h gives
/// the polar rotation's first and second derivatives with respect to H):
///   dE/dx = Q K u + (dH/dx)^T G,  G_m = sum_i (K u)_i . (dQ/dH_m^T (x_i - c)).
/// K u exerts no moment about the rest nodes (K annihilates infinitesimal
/// rotations), so the second term is quadratic in u: the force is SOFA's at
/// rest and under rigid motions, and differs from it by a relative O(strain)
/// elsewhere (tests/verification/test_element_fem.cpp measures it). The
/// Hessian is exact (second derivatives of Q included) and symmetric.
/// Edges (SOFA's "hexahedron" and "triangle") takes Q instead as the
/// Gram-Schmidt frame of H's first two columns, chosen edges of the element
/// (the averaged x and y edges of a hexahedron, edges 0-1 and 0-2 of a
/// tetrahedron): H = x W again, and Q(rest) is the rest frame Q0, so u is
/// taken in it, u = Q^T (x - c) - Q0^T (X - c0), with K rotated to match
/// (SOFA's rotation relative to the initial one).
/// Identity (SOFA's "identity") is linear elasticity, E = 1/2 (x - X)^T K (x - X).
/// Where det H <= 0 the polar rotation is not defined (the edge frame: where
/// the edges are parallel or zero): the energy is infinite, so that line
/// searches back off.

#include <limits>

#include <Eigen/Core>

#include "components/fem/HexahedronFrame.h"

namespace flexgraph::fem::element {

enum class ElementRotation { Identity, Polar, Edges };

template <int N>
class CorotatedElement {
public:
    static constexpr int D = 3 * N;
    using Nodes = Eigen::Matrix<double, 3, N>;
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    using FitWeights = Eigen::Matrix<double, N, 3>;

    /// The rigid fit's W: H = x W = sum_j x_j (X_j - c0)^T.
    static FitWeights rigidFit(const Nodes& rest) { return centred(rest).transpose(); }
    /// The edge matrix of SOFA's "triangle" frame: H = [x1 - x0, x2 - x0, 0].
    static FitWeights firstEdges() {
        FitWeights w = FitWeights::Zero();
        w(0, 0) = w(0, 1) = -1;
        w(1, 0) = w(2, 1) = 1;
        return w;
    }
    /// The affine fit's W: H (M0 / tr M0)^-1.
    static FitWeights affineFit(const Nodes& rest) {
        const Nodes p = centred(rest);
        const Mat3 m0 = p * p.transpose();
        return p.transpose() * (m0 / m0.trace()).inverse();
    }

    CorotatedElement(ElementRotation rotation, const Nodes& rest, const FitWeights& fit, const Mat& stiffness)
        : rotation_(rotation)
        , frame_(rotation == ElementRotation::Edges ? hex::FrameMethod::Large : hex::FrameMethod::Polar)
        , fit_(fit)
        , rest_(centred(rest))
        , stiffness_(stiffness) {
        if (rotation_ == ElementRotation::Identity)
            return;
        // Q0 = Q(rest): the identity up to round-off for the polar fits, the rest frame for the edge
        // frames. Expressing the rest shape in it keeps u = 0 exactly at rest.
        const Mat3 q0 = hex::frame(frame_, fitMatrix(rest));
        rest_ = q0.transpose() * rest_;
        for (int a = 0; a < N; ++a)
            for (int b = 0; b < N; ++b)
                stiffness_.template block<3, 3>(3 * a, 3 * b) =
                    q0.transpose() * stiffness.template block<3, 3>(3 * a, 3 * b) * q0;
    }

    /// Whether the rotation is defined at x (polar: det H > 0; edges: not parallel, not zero).
    bool defined(const Nodes& x) const {
        return rotation_ == ElementRotation::Identity || hex::frameDefined(frame_, fitMatrix(x));
    }
    Mat3 fitMatrix(const Nodes& x) const { return x * fit_; }
    Mat3 rotation(const Nodes& x) const {
        return rotation_ == ElementRotation::Identity ? Mat3::Identity() : hex::frame(frame_, fitMatrix(x));
    }

    double energy(const Nodes& x) const {
        if (!defined(x))
            return std::numeric_limits<double>::infinity();
        const Nodes u = rotation(x).transpose() * centred(x) - rest_;
        return 0.5 * flat(u).dot(stiffness_ * flat(u));
    }

    /// E(x), and dE/dx (node-major) in `gradient`, unspecified when E is infinite.
    double energyAndGradient(const Nodes& x, Vec& gradient) const {
        if (!defined(x))
            return std::numeric_limits<double>::infinity();
        const Nodes xc = centred(x);
        if (rotation_ == ElementRotation::Identity) {
            gradient = stiffness_ * flat(Nodes(xc - rest_));
            return 0.5 * flat(Nodes(xc - rest_)).dot(gradient);
        }
        hex::FrameDerivatives q;
        hex::frame(frame_, fitMatrix(x), q);
        const Nodes u = q.q.transpose() * xc - rest_;
        const Vec ku = stiffness_ * flat(u);
        const Nodes g = unflat(ku);
        Mat3 dEdH; // partial dE/dH at fixed x
        for (int m = 0; m < 9; ++m)
            dEdH(m % 3, m / 3) = g.cwiseProduct(q.d[m].transpose() * xc).sum();
        gradient = flat(Nodes(q.q * g + dEdH * fit_.transpose()));
        return 0.5 * flat(u).dot(ku);
    }

    /// d2E/dx2 (N/m); zero where the rotation is undefined.
    void hessian(const Nodes& x, Mat& out) const;

    /// SOFA's force -Q K u, for comparison with -dE/dx.
    Vec sofaForce(const Nodes& x) const {
        const Mat3 q = rotation(x);
        const Nodes u = q.transpose() * centred(x) - rest_;
        return -flat(Nodes(q * unflat(stiffness_ * flat(u))));
    }

    /// K in the rest rotation (N/m): SOFA's stiffness at x is its blocks turned by Q(x).
    const Mat& stiffness() const { return stiffness_; }

    static Nodes centred(const Nodes& x) { return x.colwise() - x.rowwise().mean(); }
    static Eigen::Map<const Vec> flat(const Nodes& n) { return Eigen::Map<const Vec>(n.data()); }
    static Nodes unflat(const Vec& v) { return Eigen::Map<const Nodes>(v.data()); }

private:
    ElementRotation rotation_;
    hex::FrameMethod frame_; ///< Polar, or Large for the edge frames
    FitWeights fit_;         ///< W: H = x W
    Nodes rest_;             ///< rest nodes about their centroid, in the rest rotation (m)
    Mat stiffness_;          ///< K on rest_ (N/m)
};

// H = dQb K Qb^T (x fixed H) + Hxm L + L^T Hxm^T + L^T Hmm L, L = dH/dx, with
//   Hxm(:, m) = vec(dQ_m g + Q (K w_m)),   w_m = vec(dQ_m^T xc),
//   Hmm(m, n) = w_m^T K w_n + <g, d2Q_mn^T xc>,   g = K u (3 x N)
// (as CorotatedHexahedron.cpp, with the fit weights for the edge weights).
template <int N>
void CorotatedElement<N>::hessian(const Nodes& x, Mat& out) const {
    if (rotation_ == ElementRotation::Identity) {
        out = stiffness_;
        return;
    }
    if (!defined(x)) {
        out.setZero();
        return;
    }
    using MatD9 = Eigen::Matrix<double, D, 9>;
    const Nodes xc = centred(x);
    hex::FrameSecondDerivatives q;
    hex::frame(frame_, fitMatrix(x), q);
    const Nodes g = unflat(stiffness_ * flat(Nodes(q.q.transpose() * xc - rest_)));
    MatD9 w, hxm, l;
    for (int m = 0; m < 9; ++m)
        w.col(m) = flat(Nodes(q.d[m].transpose() * xc));
    const MatD9 kw = stiffness_ * w;
    for (int m = 0; m < 9; ++m)
        hxm.col(m) = flat(Nodes(q.d[m] * g + q.q * unflat(kw.col(m))));
    Eigen::Matrix<double, 9, 9> hmm = w.transpose() * kw;
    for (int m = 0; m < 9; ++m)
        for (int n = 0; n < 9; ++n)
            hmm(m, n) += g.cwiseProduct(q.dd[m + 9 * n].transpose() * xc).sum();
    // L(3 i + r, r + 3 c) = W(i, c): dH_rc/dx_i[r].
    l.setZero();
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            for (int i = 0; i < N; ++i)
                l(3 * i + r, r + 3 * c) = fit_(i, c);
    for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b)
            out.template block<3, 3>(3 * a, 3 * b) =
                q.q * stiffness_.template block<3, 3>(3 * a, 3 * b) * q.q.transpose();
    const Mat cross = hxm * l.transpose();
    out += cross + cross.transpose() + l * hmm * l.transpose();
    out = 0.5 * (out + out.transpose()).eval();
}

} // namespace flexgraph::fem::element
