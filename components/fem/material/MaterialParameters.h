#pragma once
/// Checks shared by the hyperelastic materials' ParameterSet validators: each
/// returns "" when the check passes, else a sentence naming the material, the
/// parameter, its position in ParameterSet and the value.

#include <span>
#include <string>
#include <string_view>

namespace flexgraph::fem::parameters {

/// The count and finiteness of a ParameterSet; `layout` is e.g. "[mu lambda]".
std::string checkShape(std::string_view material, std::string_view layout, int count,
                       std::span<const double> parameters);

/// value > bound (strict) or value >= bound.
std::string checkAbove(std::string_view material, std::string_view what, double value, double bound, bool strict,
                       std::string_view reason);

/// A [mu lambda] ParameterSet's shape, and mu > 0 (NeoHookean, StVenantKirchhoff).
std::string checkMuLambda(std::string_view material, std::span<const double> parameters);

} // namespace flexgraph::fem::parameters
