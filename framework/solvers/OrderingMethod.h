#pragma once
/// Fill-reducing orderings for direct solvers (SOFA's AMDOrderingMethod,
/// MetisOrderingMethod and NaturalOrderingMethod). A direct solver links one with orderingMethod="@..."
/// or finds one in its node; without one it uses AMD.

#include "framework/core/Component.h"

namespace flexgraph {

class OrderingMethod : public Component {
public:
    enum class Kind { Amd, Metis, Natural };
    virtual Kind kind() const = 0;
};

} // namespace flexgraph
