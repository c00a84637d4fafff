/// TriangularFEMForceFieldOptim<Vec3d> (SOFA's tag and fields): SOFA's faster
/// version of TriangularFEMForceField, the same corotational triangle of Nesme,
/// Payan and Faure (2005); here the same element, MembraneForceField.h (`large`:
/// the corotated energy with the polar rotation; E per unit thickness, N/m,
/// TriangularMembrane.h). restScale scales the rest triangles (SOFA's
/// pre-stretched material: 0.97 makes the sheet 3 % smaller at rest, so it
/// starts stretched). SOFA's component has no method field, yet its scenes set
/// method="large"; it is accepted, and only "large", its one method. Its
/// damping (a ratio of damping to stiffness) is refused unless 0, its default:
/// no damping of that kind is implemented here.

#include "components/shell/TriangularMembrane.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class TriangularFEMForceFieldOptim final : public shell::TriangularMembrane {
public:
    Data<double> d_restScale{this, "restScale", 1.0,
                             "scale of the rest triangles (a pre-stretched sheet when below 1); SOFA's default 1",
                             rules::positive<double>()};
    Data<double> d_damping{this, "damping", 0.0,
                           "SOFA's ratio of damping to stiffness: only 0 (its default) is supported",
                           Rule<double>{"0", [](const double& v) {
                                            return v == 0 ? std::string()
                                                          : std::string("only 0 is supported: SOFA's damping ratio "
                                                                        "is not implemented (use the ODE solver's "
                                                                        "Rayleigh damping)");
                                        }}};
    Data<std::string> d_method{this, "method", "large",
                               "not a field of SOFA's component, which SOFA's scenes set anyway: only large, "
                               "the corotated element, its one method",
                               rules::oneOf({"large"})};

    void init(InitContext& ctx) override { buildOnTriangles(ctx, d_restScale.value(), shell::MembraneMethod::Large); }
};

const bool registered = registerComponent<TriangularFEMForceFieldOptim>(
    {.tag = "TriangularFEMForceFieldOptim",
     .description = "SOFA's optimised corotational triangle: the membrane of TriangularFEMForceField (large), with "
                    "SOFA's restScale",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
