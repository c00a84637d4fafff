#pragma once
/// The linear (small-strain) plane-stress membrane of `method="small"`: linear
/// elasticity of the in-plane displacement, in the rest plane's frame T
/// (RestTriangle.h):
///     eps = sym(T^T F) - I,   W = mu |eps|^2 + lambda*/2 tr^2(eps),   P = dW/dF = T sigma(eps)
/// and the constant tangent A(dF) = T sigma(sym(T^T dF)). E is quadratic in the
/// positions. It is invariant under translations only: a rotation Q of the
/// triangle gives eps = sym(T^T Q T) - I, whose in-plane part is (cos a - 1) I
/// for a turn by a about the normal, so the energy grows like a^4 and the force
/// like a^2 (tests/verification/test_membrane.cpp shows it). Out-of-plane
/// displacements have no stiffness at all, as linear membrane theory says.

#include "components/shell/PlaneElasticity.h"
#include "components/shell/RestTriangle.h"

namespace flexgraph::shell {

inline Mat2 smallStrain(const Mat32& frame, const Mat32& F) {
    const Mat2 h = frame.transpose() * F;
    return 0.5 * (h + h.transpose()) - Mat2::Identity();
}

/// W (J/m^3).
inline double linearEnergy(const PlaneElasticity& e, const Mat32& frame, const Mat32& F) {
    return e.energy(smallStrain(frame, F));
}

/// P = T sigma(eps) (Pa).
inline Mat32 linearStress(const PlaneElasticity& e, const Mat32& frame, const Mat32& F) {
    return frame * e.stress(smallStrain(frame, F));
}

/// A = dP/dF (Pa), constant: column k + 3 L is vec(T sigma(sym(T^T E_kL))).
inline Mat6 linearTangent(const PlaneElasticity& e, const Mat32& frame) {
    Mat6 A;
    for (int L = 0; L < 2; ++L)
        for (int k = 0; k < 3; ++k) {
            Mat32 unit = Mat32::Zero();
            unit(k, L) = 1;
            const Mat2 h = frame.transpose() * unit;
            const Mat32 dP = frame * e.stress(0.5 * (h + h.transpose()));
            A.col(k + 3 * L) << dP.col(0), dP.col(1);
        }
    return A;
}

} // namespace flexgraph::shell
