/// TrianglePressureForceField<Vec3d> (SOFA's tag): a constant vector
/// pressure on chosen triangles, times their rest area
/// (ElementPressureForceField.h). `triangleIndices` is accepted as another
/// name of `triangleList` (SOFA scenes write both).
///
/// SOFA's useConstantForce=false applies instead cauchyStress times each
/// triangle's current area vector, sigma A n / 3 per corner, ignoring
/// `pressure`. That traction has a potential only for an isotropic stress
/// s I on a closed surface (then it is the follower pressure s, whose
/// potential is -s V), so flexgraph refuses it and points to
/// SurfacePressureForceField, which models that case exactly.

#include "components/mechanicalload/ElementPressureForceField.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class TrianglePressureForceField final : public ElementPressureForceField<Triangle> {
public:
    Data<bool> d_useConstantForce{this, "useConstantForce", true,
                                  "true: pressure times the rest area (the only choice: see the description)"};
    Data<std::vector<double>> d_cauchyStress{
        this, "cauchyStress", {}, "no effect: SOFA uses it only with useConstantForce=false, which is refused"};

    TrianglePressureForceField() { addAlias(d_list, "triangleIndices"); }

    void init(InitContext& ctx) override {
        if (!d_useConstantForce.value())
            throw ComponentError("useConstantForce=false (cauchyStress times the current area) is not supported: a "
                                 "traction sigma n on the moving surface has a potential only for an isotropic "
                                 "sigma = s I on a closed surface; use SurfacePressureForceField pressure=s for that");
        if (d_cauchyStress.isSet()) // SOFA ignores it too with the rest area
            ctx.diagnostics().notice(location(), path(), "cauchyStress has no effect with useConstantForce=true");
        ElementPressureForceField<Triangle>::init(ctx);
    }
};

const bool registered = registerComponent<TrianglePressureForceField>(
    {.tag = "TrianglePressureForceField",
     .description = "Constant vector pressure on chosen triangles times their rest area (an external load)",
     .templateName = "Vec3d"});

} // namespace

} // namespace flexgraph
