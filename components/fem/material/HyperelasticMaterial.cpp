#include "components/fem/material/HyperelasticMaterial.h"

#include <stdexcept>
#include <vector>

#include "framework/core/Text.h"

namespace flexgraph::fem {

namespace {

static_assert(std::variant_size_v<HyperelasticMaterial> == hyperelasticMaterialNames.size(),
              "withMaterialType and hyperelasticMaterialNames must list every material");

/// Calls f(M{}) for the material type M named `materialName`; false if none is.
template <class Visitor>
bool withMaterialType(std::string_view materialName, Visitor&& f) {
    bool found = false;
    auto tryOne = [&]<class M>(M) {
        if (!found && materialName == M::name) {
            found = true;
            f(M{});
        }
    };
    tryOne(NeoHookean{});
    tryOne(MooneyRivlin{});
    tryOne(StVenantKirchhoff{});
    tryOne(ArrudaBoyce{});
    return found;
}

std::string unknownName(std::string_view materialName) {
    const std::vector<std::string> names(hyperelasticMaterialNames.begin(), hyperelasticMaterialNames.end());
    std::string known;
    for (const auto& n : names)
        known += (known.empty() ? "" : ", ") + n;
    return "unknown hyperelastic material '" + std::string(materialName) + "'" + text::suggestion(materialName, names) +
           " (known: " + known + ")";
}

} // namespace

std::string validateHyperelasticParameters(std::string_view materialName, std::span<const double> parameters) {
    std::string message;
    if (!withMaterialType(materialName, [&]<class M>(M) { message = M::validate(parameters); }))
        return unknownName(materialName);
    return message;
}

HyperelasticMaterial makeHyperelasticMaterial(std::string_view materialName, std::span<const double> parameters) {
    if (std::string message = validateHyperelasticParameters(materialName, parameters); !message.empty())
        throw std::invalid_argument(message);
    HyperelasticMaterial material;
    withMaterialType(materialName, [&]<class M>(M) { material = M::fromParameters(parameters); });
    return material;
}

} // namespace flexgraph::fem
