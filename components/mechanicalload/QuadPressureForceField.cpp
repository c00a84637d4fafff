/// QuadPressureForceField<Vec3d> (SOFA's tag): a constant vector pressure on
/// chosen quads, times their rest area (ElementPressureForceField.h).

#include "components/mechanicalload/ElementPressureForceField.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class QuadPressureForceField final : public ElementPressureForceField<Quad> {};

const bool registered = registerComponent<QuadPressureForceField>(
    {.tag = "QuadPressureForceField",
     .description = "Constant vector pressure on chosen quads times their rest area (an external load)",
     .templateName = "Vec3d"});

} // namespace

} // namespace flexgraph
