/// TriangularFEMForceField<Vec3d> (SOFA's tag and fields): a membrane of linear
/// triangles, corotated (`large`) or linear (`small`): MembraneForceField.h.
/// SOFA's component has no thickness: its youngModulus is per unit thickness
/// (TriangularMembrane.h; a sheet of thickness h and modulus E' has E = E' h).
/// SOFA's show* display fields are accepted with a notice
/// (framework/core/DisplayOnly.h).

#include "components/shell/TriangularMembrane.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class TriangularFEMForceField final : public shell::TriangularMembrane {
public:
    Data<std::string> d_method{
        this, "method", "large",
        "large: corotated, with the polar rotation (an exact energy; SOFA's QR rotation agrees to first order "
        "in the strain); small: linear plane-stress elasticity, invariant under translations only",
        rules::oneOf({"large", "small"})};

    void init(InitContext& ctx) override {
        buildOnTriangles(ctx, 1.0,
                         d_method.value() == "small" ? shell::MembraneMethod::Small : shell::MembraneMethod::Large);
    }
};

const bool registered = registerComponent<TriangularFEMForceField>(
    {.tag = "TriangularFEMForceField",
     .description = "Membrane of linear triangles, plane stress (SOFA's tag): corotated with the polar rotation "
                    "(large) or linear (small); exact energy, force and stiffness",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
