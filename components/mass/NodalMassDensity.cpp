#include "components/mass/NodalMassDensity.h"

#include <cmath>
#include <string>

#include "framework/core/Error.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

Rule<std::vector<double>> NodalMassDensity::positiveList() {
    return {"each > 0 (kg/m^3)", [](const std::vector<double>& v) {
                if (v.empty())
                    return std::string("give at least one value");
                for (double x : v)
                    if (!(x > 0) || !std::isfinite(x))
                        return "every value must be a finite number > 0 (kg/m^3), not " + text::formatDouble(x);
                return std::string();
            }};
}

std::vector<double> NodalMassDensity::perPoint(std::size_t pointCount) const {
    const std::vector<double>& v = d_property.value();
    if (v.size() == 1)
        return std::vector<double>(pointCount, v[0]);
    if (v.size() != pointCount)
        throw ComponentError(path() + ".property has " + std::to_string(v.size()) +
                             " values: give one, or one per point (" + std::to_string(pointCount) + ")");
    return v;
}

namespace {
const bool registered = registerComponent<NodalMassDensity>(
    {.tag = "NodalMassDensity",
     .description = "A mass density (kg/m^3) given at the nodes, uniform or per point, for FEMMass",
     .templateName = "d",
     .templateAliases = {"double", "f", "float"}});
} // namespace

} // namespace flexgraph
