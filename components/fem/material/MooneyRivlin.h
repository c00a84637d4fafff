#pragma once
/// Compressible Mooney-Rivlin material with SOFA's ParameterSet [c1 c2 k0]
/// (C10, C01 and the bulk modulus in the usual notation; SOFA's documentation
/// calls the first value C01, which its code does not do):
///   W = c1 (J^-2/3 I1 - 3) + c2 (J^-4/3 I2 - 3) + k0/2 (ln J)^2     (J/m^3)
/// with C = F^T F, I1 = tr C, I2 = (I1^2 - tr C^2)/2, J = det F. SOFA's energy
/// function has a typo (J^0 for J^-4/3); its stress and tangent, and this
/// energy, are the formula above. With a = J^-2/3, b = a^2, g = vec(F^-T),
/// Q = dI2/dF = 2 (I1 F - F C) and T(iJ, kL) = (F^-T)_iL (F^-T)_kJ:
///   P = c1 a (2 F - 2/3 I1 F^-T) + c2 b (Q - 4/3 I2 F^-T) + k0 ln J F^-T
///   dP/dF = c1 a [2 II - 4/3 (f g^T + g f^T) + 4/9 I1 g g^T + 2/3 I1 T]
///         + c2 b [dQ/dF - 4/3 (q g^T + g q^T) + 16/9 I2 g g^T + 4/3 I2 T]
///         + k0 [g g^T - ln J T]
///   dQ/dF(iJ, kL) = 2 [2 F_iJ F_kL + I1 d_ik d_JL - d_ik C_LJ - F_iL F_kJ - (F F^T)_ik d_JL]
/// (f = vec F, q = vec Q; see HyperelasticTensor.h for vec). At F = I the
/// shear modulus is mu = 2 (c1 + c2) and the bulk modulus is k0 (Pa).

#include <span>
#include <string>
#include <string_view>

#include "components/fem/material/HyperelasticTensor.h"

namespace flexgraph::fem {

struct MooneyRivlin {
    static constexpr std::string_view name = "MooneyRivlin";
    static constexpr int parameterCount = 3;

    double c1 = 0; ///< C10 (Pa), ParameterSet[0]
    double c2 = 0; ///< C01 (Pa), ParameterSet[1]
    double k0 = 0; ///< bulk modulus (Pa), ParameterSet[2]

    /// "" if `parameters` is a valid ParameterSet, else why not: three finite
    /// values, c1 + c2 > 0 (a positive shear modulus) and k0 > 0 (with k0 = 0
    /// nothing resists a change of volume and the stiffness is singular).
    static std::string validate(std::span<const double> parameters);
    /// The material of a ParameterSet that validate() accepts.
    static MooneyRivlin fromParameters(std::span<const double> parameters);

    double shearModulus() const { return 2 * (c1 + c2); } ///< at F = I (Pa)
    double bulkModulus() const { return k0; }             ///< at F = I (Pa)

    /// W(F) (J/m^3); +infinity when det F <= 0.
    double energy(const Mat3& F) const;
    /// P(F) (Pa); requires det F > 0 (NaN otherwise).
    Mat3 stress(const Mat3& F) const;
    /// dP/dF (Pa); requires det F > 0 (NaN otherwise).
    Mat9 tangent(const Mat3& F) const;
};

} // namespace flexgraph::fem
