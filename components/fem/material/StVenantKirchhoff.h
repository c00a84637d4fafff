#pragma once
/// St Venant-Kirchhoff material with SOFA's ParameterSet [mu lambda] (SOFA's
/// material/STVenantKirchhoff.h reads parameterArray[0] as mu and [1] as lambda):
///   W = lambda/2 (tr E)^2 + mu tr(E^2),  E = (F^T F - I)/2      (J/m^3)
///   P = F S,  S = lambda tr(E) I + 2 mu E                        (Pa)
///   dP/dF(iJ, kL) = d_ik S_LJ + lambda F_iJ F_kL + mu (F_iL F_kJ + (F F^T)_ik d_JL)
/// (see HyperelasticTensor.h for vec). SOFA's energy differs from this one by
/// a constant (-3 mu/4 - 9 lambda/8); this one is 0 at F = I.
///
/// The polynomial energy is finite for an inverted element, but energy()
/// returns +infinity when det F <= 0, as the other materials do, so that a
/// line search rejects inverted states. stress() and tangent() are those of the
/// polynomial and are defined for every F.

#include <span>
#include <string>
#include <string_view>

#include "components/fem/material/HyperelasticTensor.h"

namespace flexgraph::fem {

struct StVenantKirchhoff {
    static constexpr std::string_view name = "StVenantKirchhoff";
    static constexpr int parameterCount = 2;

    double mu = 0;     ///< shear modulus (Pa), ParameterSet[0]
    double lambda = 0; ///< first Lame parameter (Pa), ParameterSet[1]

    /// "" if `parameters` is a valid ParameterSet, else why not: two finite
    /// values, mu > 0 and lambda + 2 mu / 3 > 0 (the bulk modulus: with both
    /// W is a positive definite quadratic form in E).
    static std::string validate(std::span<const double> parameters);
    /// The material of a ParameterSet that validate() accepts.
    static StVenantKirchhoff fromParameters(std::span<const double> parameters);

    double shearModulus() const { return mu; }                 ///< at F = I (Pa)
    double bulkModulus() const { return lambda + 2 * mu / 3; } ///< at F = I (Pa)

    /// W(F) (J/m^3); +infinity when det F <= 0.
    double energy(const Mat3& F) const;
    /// P(F) (Pa).
    Mat3 stress(const Mat3& F) const;
    /// dP/dF (Pa).
    Mat9 tangent(const Mat3& F) const;
};

} // namespace flexgraph::fem
