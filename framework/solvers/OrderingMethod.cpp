#include "framework/solvers/OrderingMethod.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

/// Approximate minimum degree ordering (Eigen's AMD, CHOLMOD's AMD).
class AmdOrderingMethod final : public OrderingMethod {
public:
    Kind kind() const override { return Kind::Amd; }
};

/// No reordering: the matrix is factorised in DOF order.
class NaturalOrderingMethod final : public OrderingMethod {
public:
    Kind kind() const override { return Kind::Natural; }
};

const bool registeredAmd = registerComponent<AmdOrderingMethod>(
    {.tag = "AMDOrderingMethod",
     .description = "Approximate minimum degree fill-reducing ordering for direct solvers"});
const bool registeredNatural = registerComponent<NaturalOrderingMethod>(
    {.tag = "NaturalOrderingMethod", .description = "Identity ordering (no fill reduction) for direct solvers"});

} // namespace
} // namespace flexgraph
