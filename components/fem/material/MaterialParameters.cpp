#include "components/fem/material/MaterialParameters.h"

#include <cmath>

#include "framework/core/Text.h"

namespace flexgraph::fem::parameters {

std::string checkShape(std::string_view material, std::string_view layout, int count,
                       std::span<const double> parameters) {
    const std::string head = std::string(material) + " ParameterSet is " + std::string(layout) + ": ";
    if (parameters.size() != static_cast<std::size_t>(count))
        return head + "it needs " + std::to_string(count) + " values, got " + std::to_string(parameters.size());
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (!std::isfinite(parameters[i]))
            return head + "value " + std::to_string(i) + " is not a finite number";
    return {};
}

std::string checkAbove(std::string_view material, std::string_view what, double value, double bound, bool strict,
                       std::string_view reason) {
    if (strict ? value > bound : value >= bound)
        return {};
    return std::string(material) + ": " + std::string(what) + " must be " + (strict ? "> " : ">= ") +
           text::formatDouble(bound) + " Pa (" + std::string(reason) + "), got " + text::formatDouble(value);
}

std::string checkMuLambda(std::string_view material, std::span<const double> p) {
    if (auto e = checkShape(material, "[mu lambda] (Pa)", 2, p); !e.empty())
        return e;
    return checkAbove(material, "mu (ParameterSet[0], shear modulus)", p[0], 0, true, "a solid resists shear");
}

} // namespace flexgraph::fem::parameters
