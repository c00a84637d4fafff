#pragma once
/// NodalMassDensity (SOFA's tag and field, template "d"): a mass density
/// (kg/m^3) given at the nodes, `property`: one value (uniform) or one per
/// point of the state in context. FEMMass (and anything else that
/// integrates a density) finds it in its own node, then in the ancestors,
/// or through its `nodalMassDensity` link, and interpolates it with the
/// element's shape functions.

#include <vector>

#include "framework/core/Component.h"
#include "framework/core/Data.h"

namespace flexgraph {

class NodalMassDensity final : public Component {
public:
    Data<std::vector<double>> d_property{this,
                                         "property",
                                         {1.0},
                                         "the density (kg/m^3): one value for every point, or one per point; "
                                         "SOFA's default 1",
                                         positiveList()};

    /// The density at each of `pointCount` points; throws ComponentError
    /// when the list has neither one value nor pointCount.
    std::vector<double> perPoint(std::size_t pointCount) const;

private:
    static Rule<std::vector<double>> positiveList();
};

} // namespace flexgraph
