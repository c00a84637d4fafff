#pragma once
/// Arruda-Boyce (eight-chain) material as SOFA's material/BoyceAndArruda.h
/// defines it, ParameterSet [mu k0]: the first five terms of the inverse
/// Langevin series with the chain locking stretch fixed at lambda_m^2 = N = 8,
/// and a logarithmic volumetric part:
///   W = mu sum_{i=1..5} alpha_i (Ibar1^i - 3^i) + k0/2 (ln J)^2        (J/m^3)
///   alpha = 1/2, 1/(20 N), 11/(1050 N^2), 19/(7000 N^3), 519/(673750 N^4)
/// with Ibar1 = J^-2/3 tr(F^T F), J = det F. Writing psi(Ibar1) for the
/// series and a = J^-2/3, f = vec F, g = vec F^-T,
/// T(iJ, kL) = (F^-T)_iL (F^-T)_kJ (HyperelasticTensor.h):
///   dIbar1/dF = d = a (2 F - 2/3 I1 F^-T)
///   P = psi' d + k0 ln J F^-T
///   dP/dF = psi'' d d^T + psi' a [2 II - 4/3 (f g^T + g f^T) + 4/9 I1 g g^T + 2/3 I1 T]
///         + k0 [g g^T - ln J T]
/// SOFA's second Piola-Kirchhoff stress is F^-1 P of this W (checked term by
/// term). At F = I the shear modulus is 2 psi'(3) = mu (1 + 3/(5N) + 99/(175 N^2)
/// + 513/(875 N^3) + 42039/(67375 N^4)) = 1.0851 mu and the bulk modulus is k0:
/// SOFA's mu is the chain modulus, not the small-strain shear modulus.

#include <span>
#include <string>
#include <string_view>

#include "components/fem/material/HyperelasticTensor.h"

namespace flexgraph::fem {

struct ArrudaBoyce {
    static constexpr std::string_view name = "ArrudaBoyce";
    static constexpr int parameterCount = 2;

    double mu = 0; ///< chain modulus (Pa), ParameterSet[0]
    double k0 = 0; ///< bulk modulus (Pa), ParameterSet[1]

    /// "" if `parameters` is a valid ParameterSet, else why not: two finite
    /// values, mu > 0 and k0 > 0 (with k0 = 0 nothing resists a change of
    /// volume and the stiffness is singular).
    static std::string validate(std::span<const double> parameters);
    /// The material of a ParameterSet that validate() accepts.
    static ArrudaBoyce fromParameters(std::span<const double> parameters);

    double shearModulus() const;              ///< at F = I (Pa): 2 psi'(3)
    double bulkModulus() const { return k0; } ///< at F = I (Pa)

    /// W(F) (J/m^3); +infinity when det F <= 0.
    double energy(const Mat3& F) const;
    /// P(F) (Pa); requires det F > 0 (NaN otherwise).
    Mat3 stress(const Mat3& F) const;
    /// dP/dF (Pa); requires det F > 0 (NaN otherwise).
    Mat9 tangent(const Mat3& F) const;
};

} // namespace flexgraph::fem
