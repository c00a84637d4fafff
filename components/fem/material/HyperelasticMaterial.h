#pragma once
/// The hyperelastic constitutive models of the tetrahedral FEM
/// (TetrahedronHyperelasticityFEMForceField): each material is a small struct
/// of parameters with three non-virtual functions of the deformation gradient
/// F = dx/dX (Mat3):
///   energy(F)  strain energy density W (J/m^3), +infinity when det F <= 0;
///   stress(F)  first Piola-Kirchhoff stress P = dW/dF (Pa);
///   tangent(F) dP/dF as a 9 x 9 matrix over column-major vec(F):
///              A(i + 3 J, k + 3 L) = dP_iJ / dF_kL (Pa), symmetric.
/// None allocates. A force field holds a HyperelasticMaterial and dispatches
/// once per pass (std::visit around its element loop), not per element.
/// Materials and ParameterSet meanings are SOFA's (see each header):
///   ArrudaBoyce [mu k0], NeoHookean [mu lambda], MooneyRivlin [c1 c2 k0],
///   StVenantKirchhoff [mu lambda].

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "components/fem/material/ArrudaBoyce.h"
#include "components/fem/material/MooneyRivlin.h"
#include "components/fem/material/NeoHookean.h"
#include "components/fem/material/StVenantKirchhoff.h"

namespace flexgraph::fem {

using HyperelasticMaterial = std::variant<NeoHookean, MooneyRivlin, StVenantKirchhoff, ArrudaBoyce>;

/// The accepted materialName values.
inline constexpr std::array<std::string_view, 4> hyperelasticMaterialNames{NeoHookean::name, MooneyRivlin::name,
                                                                           StVenantKirchhoff::name, ArrudaBoyce::name};

/// "" if `materialName` is known and `parameters` is a valid ParameterSet for
/// it, else a message saying what is wrong (with the closest known name for a
/// misspelled material).
std::string validateHyperelasticParameters(std::string_view materialName, std::span<const double> parameters);

/// The material; throws std::invalid_argument with validateHyperelasticParameters'
/// message when the name or the parameters are bad.
HyperelasticMaterial makeHyperelasticMaterial(std::string_view materialName, std::span<const double> parameters);

} // namespace flexgraph::fem
