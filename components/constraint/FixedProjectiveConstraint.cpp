/// FixedProjectiveConstraint<Vec3d | Rigid3d | Vec1d | Vec2d | Rigid2d> (alias FixedConstraint): holds
/// chosen points (all their DOFs, rotations included) where they are.

#include <array>

#include "components/constraint/FixPoints.h"
#include "framework/core/Messages.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/ProjectiveConstraint.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

namespace {

template <class Types>
class FixedProjectiveConstraint final : public ProjectiveConstraint {
public:
    Data<std::vector<Index>> d_indices{
        this, "indices", {0}, "points to fix; SOFA's default is point 0 alone (a notice says so)"};
    Data<bool> d_fixAll{this, "fixAll", false, "fix every point"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        if (!d_indices.isSet() && !d_fixAll.value())
            ctx.diagnostics().notice(location(), path(), "no indices given: fixing point 0, as SOFA does");
        requireIndicesIn(d_indices.value(), *state_);
    }

    void declareDofs(DofMap& map) override { fixWholePoints<Types>(map, *state_, d_indices.value(), d_fixAll.value()); }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    const MechanicalState* state_ = nullptr;
};

const ComponentInfo info{.tag = "FixedProjectiveConstraint",
                         .description = "Fixes chosen points (all their DOFs)",
                         .aliases = {"FixedConstraint"}};
const bool registered = registerForAllStateTypes<FixedProjectiveConstraint>(info) &&
                        registerPlanarFrameVariant<FixedProjectiveConstraint>(info);

} // namespace
} // namespace flexgraph
