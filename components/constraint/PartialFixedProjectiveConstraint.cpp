/// PartialFixedProjectiveConstraint<Vec3d | Rigid3d | Rigid2d> (SOFA's tag and
/// fields): holds chosen DOFs of chosen points where they are. fixedDirections
/// has one flag per DOF of a point (x y z on Vec3d; x y z, then the
/// world-frame rotations about x y z on Rigid3d; x y theta on Rigid2d); a
/// flagged DOF is fixed, the others stay
/// free. This is how a symmetry plane is modelled: fixing only the normal
/// component lets the points slide in the plane. A DOF fixed here and by a
/// FixedProjectiveConstraint is fixed once; a grasp's slave DOF cannot also be
/// fixed (conflicting constraints).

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

/// Each flag of fixedDirections is 0 or 1.
Rule<std::vector<Index>> flags() {
    return {"each 0 or 1", [](const std::vector<Index>& v) {
                for (Index x : v)
                    if (x > 1)
                        return std::string("every flag must be 0 (free) or 1 (fixed), got ") + std::to_string(x);
                return std::string();
            }};
}

template <class Types>
class PartialFixedProjectiveConstraint final : public ProjectiveConstraint {
public:
    Data<std::vector<Index>> d_indices{
        this, "indices", {0}, "points to constrain; SOFA's default is point 0 alone (a notice says so)"};
    Data<bool> d_fixAll{this, "fixAll", false, "constrain every point"};
    Data<std::vector<Index>> d_fixedDirections{this, "fixedDirections", std::vector<Index>(Types::dofSize, 1),
                                               "one flag per DOF of a point, 1 = fixed, 0 = free: 'x y z' on "
                                               "Vec3d, 'x y z rx ry rz' (world axes) on Rigid3d, 'x y theta' on "
                                               "Rigid2d",
                                               flags()};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        if (!d_indices.isSet() && !d_fixAll.value())
            ctx.diagnostics().notice(location(), path(), "no indices given: constraining point 0, as SOFA does");
        requireIndicesIn(d_indices.value(), *state_);
        const std::vector<Index>& directions = d_fixedDirections.value();
        if (static_cast<int>(directions.size()) != Types::dofSize)
            throw ComponentError("fixedDirections has " + std::to_string(directions.size()) + " flags; a " +
                                 std::string(Types::name) + " point has " + std::to_string(Types::dofSize) +
                                 " DOFs, one flag each");
        fixed_.clear();
        for (int k = 0; k < Types::dofSize; ++k)
            if (directions[static_cast<std::size_t>(k)] == 1)
                fixed_.push_back(k);
        if (fixed_.empty())
            throw ComponentError("fixedDirections flags no DOF (all 0): the constraint would fix nothing");
    }

    void declareDofs(DofMap& map) override {
        fixPoints<Types>(map, *state_, d_indices.value(), d_fixAll.value(), fixed_);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    const MechanicalState* state_ = nullptr;
    std::vector<int> fixed_; ///< the flagged DOF offsets within a point
};

const ComponentInfo info{.tag = "PartialFixedProjectiveConstraint",
                         .description =
                             "Fixes chosen DOFs (fixedDirections) of chosen points: symmetry planes, sliding supports",
                         .aliases = {"PartialFixedConstraint"}};
const bool registered = registerForStateTypes<PartialFixedProjectiveConstraint>(info) &&
                        registerPlanarFrameVariant<PartialFixedProjectiveConstraint>(info);

} // namespace
} // namespace flexgraph
