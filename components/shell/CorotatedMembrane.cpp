#include "components/shell/CorotatedMembrane.h"

#include <cmath>

namespace flexgraph::shell {

std::optional<PolarFactors> polarFactors(const Mat32& F) {
    const Vec3 cross = F.col(0).cross(F.col(1));
    const double J = cross.norm();
    if (!(J > 0) || !std::isfinite(J))
        return std::nullopt;
    const Mat2 C = F.transpose() * F;
    PolarFactors p;
    p.areaRatio = J;
    p.trace = std::sqrt(C.trace() + 2 * J);
    p.stretch = (C + J * Mat2::Identity()) / p.trace;
    p.rotation = F * (p.trace * Mat2::Identity() - p.stretch) / J;
    p.normal = cross / J;
    return p;
}

double corotatedEnergy(const PlaneElasticity& e, const PolarFactors& p) {
    // From the entries of S - I, not from tr C - 2 t + 2: near rest the latter
    // loses the energy (order strain^2) to round-off of order 1.
    const Mat2 strain = p.stretch - Mat2::Identity();
    return e.energy(strain);
}

Mat32 corotatedStress(const PlaneElasticity& e, const PolarFactors& p) {
    return p.rotation * e.stress(p.stretch - Mat2::Identity());
}

Mat6 corotatedTangent(const PlaneElasticity& e, const PolarFactors& p) {
    const Mat32& R = p.rotation;
    Vec6 r, g;
    r << R.col(0), R.col(1);
    g << R.col(1), -R.col(0);
    const Mat2 stretchInverse = (p.trace * Mat2::Identity() - p.stretch) / p.areaRatio;
    const Mat3 nn = p.normal * p.normal.transpose();
    Mat6 dR = g * g.transpose() / p.trace;
    for (int J = 0; J < 2; ++J)
        for (int L = 0; L < 2; ++L)
            dR.block<3, 3>(3 * J, 3 * L) += stretchInverse(L, J) * nn;
    const double c = e.lambda * (p.trace - 2) - 2 * e.mu;
    Mat6 A = c * dR;
    A.noalias() += e.lambda * r * r.transpose();
    A.diagonal().array() += 2 * e.mu;
    return A;
}

} // namespace flexgraph::shell
