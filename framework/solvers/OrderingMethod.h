#pragma once
/// Fill-reducing orderings for direct solvers (SOFA's AMDOrderingMethod,
/// MetisOrderingMethod and NaturalOrderingMethod). A direct solver links one with orderingMethod="@..."
/// or finds one in its node; without one SparseLDLSolver uses METIS and
/// CholmodSolver its own choice (see each solver's help).

#include "framework/core/Component.h"

namespace flexgraph {

class OrderingMethod : public Component {
public:
    enum class Kind { Amd, Metis, Natural };
    virtual Kind kind() const = 0;
};

} // namespace flexgraph
