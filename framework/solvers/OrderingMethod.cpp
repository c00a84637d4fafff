#include "framework/solvers/OrderingMethod.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

/// Approximate minimum degree ordering (Eigen's AMD, CHOLMOD's AMD).
class AmdOrderingMethod final : public OrderingMethod {
public:
    Kind kind() const override { return Kind::Amd; }
};

/// METIS nested dissection: far less fill than AMD on 3D meshes.
class MetisOrderingMethod final : public OrderingMethod {
public:
    Kind kind() const override { return Kind::Metis; }
};

/// No reordering: the matrix is factorised in DOF order.
class NaturalOrderingMethod final : public OrderingMethod {
public:
    Kind kind() const override { return Kind::Natural; }
};

const bool registeredAmd = registerComponent<AmdOrderingMethod>(
    {.tag = "AMDOrderingMethod",
     .description = "Approximate minimum degree fill-reducing ordering for direct solvers"});
const bool registeredMetis = registerComponent<MetisOrderingMethod>(
    {.tag = "MetisOrderingMethod", .description = "METIS nested-dissection fill-reducing ordering for direct solvers"});
const bool registeredNatural = registerComponent<NaturalOrderingMethod>(
    {.tag = "NaturalOrderingMethod", .description = "Identity ordering (no fill reduction) for direct solvers"});

} // namespace
} // namespace flexgraph
