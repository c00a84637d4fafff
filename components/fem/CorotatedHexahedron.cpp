#include "components/fem/CorotatedHexahedron.h"

#include <limits>

namespace flexgraph::fem::hex {

namespace {

using Mat24x9 = Eigen::Matrix<double, 24, 9>;
using Mat9x24 = Eigen::Matrix<double, 9, 24>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

Nodes centred(const Nodes& x) {
    return x.colwise() - x.rowwise().mean();
}

Eigen::Map<const Vec24> flat(const Nodes& n) {
    return Eigen::Map<const Vec24>(n.data());
}
Nodes unflat(const Vec24& v) {
    return Eigen::Map<const Nodes>(v.data());
}

/// L = dM/dx (9 x 24): M_rc = sum_i x_i[r] W(i, c), m = r + 3 c, DOF 3 i + r.
const Mat9x24& edgeMap() {
    static const Mat9x24 l = [] {
        Mat9x24 m = Mat9x24::Zero();
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                for (int i = 0; i < 8; ++i)
                    m(r + 3 * c, 3 * i + r) = edgeWeights()(i, c);
        return m;
    }();
    return l;
}

/// Blockwise q k_ab q^T: K in the frame q expressed in the world.
Mat24 rotatedBlocks(const Mat24& k, const Mat3& q) {
    Mat24 out;
    for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b)
            out.block<3, 3>(3 * a, 3 * b) = q * k.block<3, 3>(3 * a, 3 * b) * q.transpose();
    return out;
}

} // namespace

CorotatedHexahedron::CorotatedHexahedron(HexahedronMethod method, const Nodes& rest, double youngModulus,
                                         double poissonRatio)
    : CorotatedHexahedron(method, rest,
                          [&](const Nodes& p0) { return linearStiffness(p0, youngModulus, poissonRatio); }) {
}

Nodes CorotatedHexahedron::restInFrame(HexahedronMethod method, const Nodes& rest) {
    const Nodes c = centred(rest);
    return method == HexahedronMethod::Small ? c
                                             : Nodes(frame(frameMethodOf(method), edgeMatrix(rest)).transpose() * c);
}

bool CorotatedHexahedron::defined(const Nodes& x) const {
    return method_ == HexahedronMethod::Small || frameDefined(frameMethod(), edgeMatrix(x));
}

Mat3 CorotatedHexahedron::rotation(const Nodes& x) const {
    return method_ == HexahedronMethod::Small ? Mat3::Identity() : frame(frameMethod(), edgeMatrix(x));
}

double CorotatedHexahedron::energy(const Nodes& x) const {
    if (!defined(x))
        return std::numeric_limits<double>::infinity();
    const Nodes u = rotation(x).transpose() * centred(x) - rest_;
    return 0.5 * flat(u).dot(stiffness_ * flat(u));
}

double CorotatedHexahedron::energyAndGradient(const Nodes& x, Vec24& gradient) const {
    if (!defined(x))
        return std::numeric_limits<double>::infinity();
    const Nodes xc = centred(x);
    if (method_ == HexahedronMethod::Small) {
        const Nodes u = xc - rest_;
        gradient = stiffness_ * flat(u);
        return 0.5 * flat(u).dot(gradient);
    }
    FrameDerivatives q;
    frame(frameMethod(), edgeMatrix(x), q);
    const Nodes u = q.q.transpose() * xc - rest_;
    const Vec24 ku = stiffness_ * flat(u);
    const Nodes g = unflat(ku);
    Mat3 dEdM; // partial dE/dM at fixed x
    for (int m = 0; m < 9; ++m)
        dEdM(m % 3, m / 3) = g.cwiseProduct(q.d[m].transpose() * xc).sum();
    const Nodes total = q.q * g + dEdM * edgeWeights().transpose();
    gradient = flat(total);
    return 0.5 * flat(u).dot(ku);
}

// H = dQb K Qb^T (x fixed M) + Hxm L + L^T Hxm^T + L^T Hmm L, with
//   Hxm(:, m) = vec(dQ_m g + Q (K w_m)),   w_m = vec(dQ_m^T xc),
//   Hmm(m, n) = w_m^T K w_n + <g, d2Q_mn^T xc>,   g = K u (3 x 8).
void CorotatedHexahedron::hessian(const Nodes& x, Mat24& hessian) const {
    if (method_ == HexahedronMethod::Small) {
        hessian = stiffness_;
        return;
    }
    if (!defined(x)) {
        hessian.setZero();
        return;
    }
    const Nodes xc = centred(x);
    FrameSecondDerivatives q;
    frame(frameMethod(), edgeMatrix(x), q);
    const Nodes u = q.q.transpose() * xc - rest_;
    const Nodes g = unflat(stiffness_ * flat(u));
    Mat24x9 w, kw, hxm;
    for (int m = 0; m < 9; ++m) {
        const Nodes wm = q.d[m].transpose() * xc;
        w.col(m) = flat(wm);
    }
    kw.noalias() = stiffness_ * w;
    for (int m = 0; m < 9; ++m) {
        const Nodes column = q.d[m] * g + q.q * unflat(kw.col(m));
        hxm.col(m) = flat(column);
    }
    Mat9 hmm = w.transpose() * kw;
    for (int m = 0; m < 9; ++m)
        for (int n = 0; n < 9; ++n)
            hmm(m, n) += g.cwiseProduct(q.dd[m + 9 * n].transpose() * xc).sum();
    const Mat9x24& l = edgeMap();
    const Mat24 cross = hxm * l;
    hessian = rotatedBlocks(stiffness_, q.q) + cross + cross.transpose() + l.transpose() * hmm * l;
    hessian = 0.5 * (hessian + hessian.transpose()).eval(); // round-off only: every term is symmetric
}

Vec24 CorotatedHexahedron::sofaForce(const Nodes& x) const {
    const Mat3 q = rotation(x);
    const Nodes u = q.transpose() * centred(x) - rest_;
    const Nodes f = -q * unflat(stiffness_ * flat(u));
    return flat(f);
}

Vec6 CorotatedHexahedron::corotatedStrain(const Nodes& x, const Vec3& xi) const {
    const Nodes u = rotation(x).transpose() * centred(x) - rest_;
    double detJ = 0;
    return strainMap(rest_, xi, detJ) * flat(u);
}

} // namespace flexgraph::fem::hex
