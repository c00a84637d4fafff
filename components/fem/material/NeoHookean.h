#pragma once
/// Compressible neo-Hookean material (Bonet and Wood, Nonlinear continuum
/// mechanics for finite element analysis, 2008, eq. 6.28), as SOFA's
/// TetrahedronHyperelasticityFEMForceField defines it: ParameterSet [mu lambda].
///   W = mu/2 (I_C - 3) - mu ln J + lambda/2 (ln J)^2        (J/m^3)
///   P = mu F + (lambda ln J - mu) F^-T                      (Pa)
///   dP/dF = mu II + lambda g g^T + (mu - lambda ln J) T
/// with I_C = tr(F^T F), J = det F, g = vec(F^-T), II the 9 x 9 identity and
/// T(iJ, kL) = (F^-T)_iL (F^-T)_kJ (see HyperelasticTensor.h for vec).
/// mu and lambda are the small-strain Lame parameters (Pa).

#include <span>
#include <string>
#include <string_view>

#include "components/fem/material/HyperelasticTensor.h"

namespace flexgraph::fem {

struct NeoHookean {
    static constexpr std::string_view name = "NeoHookean";
    static constexpr int parameterCount = 2;

    double mu = 0;     ///< shear modulus (Pa), ParameterSet[0]
    double lambda = 0; ///< first Lame parameter (Pa), ParameterSet[1]

    /// "" if `parameters` is a valid ParameterSet, else why not: two finite
    /// values, mu > 0 and lambda >= 0. A negative lambda is refused because
    /// W then falls without bound as J -> 0 (lambda/2 (ln J)^2 beats -mu ln J),
    /// so an element could collapse to lower its energy.
    static std::string validate(std::span<const double> parameters);
    /// The material of a ParameterSet that validate() accepts.
    static NeoHookean fromParameters(std::span<const double> parameters);

    double shearModulus() const { return mu; }                 ///< at F = I (Pa)
    double bulkModulus() const { return lambda + 2 * mu / 3; } ///< at F = I (Pa)

    /// W(F) (J/m^3); +infinity when det F <= 0.
    double energy(const Mat3& F) const;
    /// P(F) (Pa); requires det F > 0 (NaN otherwise).
    Mat3 stress(const Mat3& F) const;
    /// dP/dF (Pa); requires det F > 0 (NaN otherwise).
    Mat9 tangent(const Mat3& F) const;
};

} // namespace flexgraph::fem
